# quadratic-coefficient variants on top of the found linear part (c3_rhs seq1 / e1-az)
import math, itertools
from cases import get
from c3_rhs import E0, G, lin, n2
def dot(a, b): return (a[0]*b[0] + a[1]*b[1]) + a[2]*b[2]
def root(qa, qb, qc):
    d = qb*qb - 4*qa*qc
    if not d >= 0: return None
    s = math.sqrt(d)
    rr = [x for x in ((-qb - s)/(2*qa), (-qb + s)/(2*qa)) if x > 0]
    return min(rr) if rr else None
def Q_fillin(V0, V1, p, rj):
    return dot(V1, V1) - 1, 2*dot(V0, V1) - 2*dot(p, V1) - 2*rj, ((dot(V0, V0) + n2(p)) - 2*dot(p, V0)) - rj*rj
def Q_xy(V0, V1, p, rj):
    # z = r eliminated by hand: (X-px)^2+(Y-py)^2 + (r-pz)^2 = (r+rj)^2
    X0, Y0, _ = V0; X1, Y1, _ = V1
    qa = X1*X1 + Y1*Y1
    qb = 2*(X0*X1 + Y0*Y1) - 2*(p[0]*X1 + p[1]*Y1) - 2*(p[2] + rj)
    qc = (X0*X0 + Y0*Y0) - 2*(p[0]*X0 + p[1]*Y0) + (n2(p) - rj*rj)
    return qa, qb, qc
def Q_rel(V0, V1, p, rj):
    # relative to the sphere centre: W = V0 - p
    W = [V0[i] - p[i] for i in range(3)]
    return dot(V1, V1) - 1, 2*dot(W, V1) - 2*rj, dot(W, W) - rj*rj
def Q_rel2(V0, V1, p, rj):
    W = [V0[0] - p[0], V0[1] - p[1]]
    qa = V1[0]*V1[0] + V1[1]*V1[1]
    qb = 2*(W[0]*V1[0] + W[1]*V1[1]) - 2*(p[2] + rj)
    qc = (W[0]*W[0] + W[1]*W[1]) + (p[2]*p[2] - rj*rj)
    return qa, qb, qc
def Q_rel3(V0, V1, p, rj):
    W = [V0[0] - p[0], V0[1] - p[1]]
    qa = V1[0]*V1[0] + V1[1]*V1[1]
    qb = 2*(W[0]*V1[0] + W[1]*V1[1]) - 2*(p[2] + rj)
    qc = ((W[0]*W[0] + W[1]*W[1]) + p[2]*p[2]) - rj*rj
    return qa, qb, qc
def Q_rel4(V0, V1, p, rj):
    W = [V0[0] - p[0], V0[1] - p[1], -p[2]]
    V = [V1[0], V1[1], 1.0]
    return dot(V, V) - 1, 2*dot(W, V) - 2*rj, dot(W, W) - rj*rj
QS = dict(fillin=Q_fillin, xy=Q_xy, rel=Q_rel, rel2=Q_rel2, rel3=Q_rel3, rel4=Q_rel4)
if __name__ == '__main__':
    cs = get('zg', None, seed=99); cs40 = get('z40', 40, seed=40); cs6 = get('z6', 6, seed=6)
    for qn, fq in QS.items():
        for s in range(3):
            m = []
            for C in (cs6, cs40, cs):
                k = 0
                for ps, rs, c, r in C:
                    X0, X1, Y0, Y1 = lin(ps, rs, E0['seq1'], G['e1-az'])
                    try: rr = root(*fq([X0, Y0, 0.0], [X1, Y1, 1.0], ps[s], rs[s]))
                    except ZeroDivisionError: rr = None
                    k += rr == r
                m.append(k)
            print(qn, s, m)
