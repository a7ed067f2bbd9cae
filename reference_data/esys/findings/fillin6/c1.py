# family A: param by r (z = r), 2x2 Cramer in x,y, quadratic from one sphere (FillIn style)
import math, itertools
from cases import get
def n2(p): return (p[0]*p[0] + p[1]*p[1]) + p[2]*p[2]
def dot(a, b): return (a[0]*b[0] + a[1]*b[1]) + a[2]*b[2]
def cand(ps, rs, var):
    p1 = ps[0]; r1 = rs[0]; n1 = n2(p1)
    a = [[pj[i] - p1[i] for i in range(3)] for pj in ps[1:]]
    e0 = [0.5*(((r1*r1 - rj*rj) - n1) + n2(pj)) for pj, rj in zip(ps[1:], rs[1:])]
    e1 = [r1 - rj for rj in rs[1:]]
    g = [e1[j] - a[j][2] for j in range(2)]
    det = a[0][0]*a[1][1] - a[1][0]*a[0][1]
    X0 = (e0[0]*a[1][1] - e0[1]*a[0][1])/det; X1 = (g[0]*a[1][1] - g[1]*a[0][1])/det
    Y0 = (a[0][0]*e0[1] - a[1][0]*e0[0])/det; Y1 = (a[0][0]*g[1] - a[1][0]*g[0])/det
    V0 = [X0, Y0, 0.0]; V1 = [X1, Y1, 1.0]
    s = var['sphere']; p4 = ps[s]; r4 = rs[s]
    qa = dot(V1, V1) - 1
    qb = 2*dot(V0, V1) - 2*dot(p4, V1) - 2*r4
    qc = ((dot(V0, V0) + n2(p4)) - 2*dot(p4, V0)) - r4*r4
    disc = qb*qb - 4*qa*qc
    if disc < 0: return None
    sq = math.sqrt(disc)
    rr = [x for x in ((-qb - sq)/(2*qa), (-qb + sq)/(2*qa)) if x > 0]
    if not rr: return None
    r = min(rr)
    return (X0 + X1*r, Y0 + Y1*r, r), r
def score(cases, var):
    m = [0, 0, 0, 0]
    for ps, rs, c, r in cases:
        try: o = cand(ps, rs, var)
        except ZeroDivisionError: o = None
        if o is None: continue
        (x, y, rr), _ = o
        m[0] += x == c[0]; m[1] += y == c[1]; m[2] += rr == r; m[3] += (x == c[0] and y == c[1] and rr == r)
    return m
if __name__ == '__main__':
    for name, bits in (('z6', 6), ('z24', 24), ('zg', None)):
        cs = get(name, bits, seed={"z6":6,"z24":24,"zg":99}[name])
        for s in (0, 1, 2):
            print(name, s, score(cs, {'sphere': s}))
