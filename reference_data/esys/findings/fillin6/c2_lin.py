# linear-part variants, checked through x = X0 + X1*r with the LIBRARY's r (decoupled from the quadratic)
import math
from cases import get
def n2(p): return (p[0]*p[0] + p[1]*p[1]) + p[2]*p[2]
def lin(ps, rs, v):
    p1 = ps[0]; r1 = rs[0]; n1 = n2(p1)
    a = [[pj[i] - p1[i] for i in range(3)] for pj in ps[1:]]
    if v.get('e0') == 'fillin': e0 = [0.5*(((r1*r1 - rj*rj) - n1) + n2(pj)) for pj, rj in zip(ps[1:], rs[1:])]
    elif v.get('e0') == '2d': e0 = [0.5*((n2(pj) - (rj*rj - r1*r1)) - n1) for pj, rj in zip(ps[1:], rs[1:])]
    elif v.get('e0') == 'c': e0 = [0.5*((n2(pj) - rj*rj) - (n1 - r1*r1)) for pj, rj in zip(ps[1:], rs[1:])]
    elif v.get('e0') == 'c2': e0 = [((n2(pj) - rj*rj) - (n1 - r1*r1))*0.5 for pj, rj in zip(ps[1:], rs[1:])]
    elif v.get('e0') == 'h': e0 = [(n2(pj) - rj*rj) - (n1 - r1*r1) for pj, rj in zip(ps[1:], rs[1:])]
    e1 = [r1 - rj for rj in rs[1:]]
    if v.get('g') == 'e1-az': g = [e1[j] - a[j][2] for j in range(2)]
    elif v.get('g') == 'kk': g = [-((ps[j+1][2] + rs[j+1]) - (p1[2] + r1)) for j in range(2)]
    f = 2.0 if v.get('e0') == 'h' else 1.0
    A = [[f*a[j][0], f*a[j][1]] for j in range(2)]
    if v.get('g') == 'kk' and f == 2.0: g = [2*x for x in g]
    det = A[0][0]*A[1][1] - A[1][0]*A[0][1]
    Nx0 = e0[0]*A[1][1] - e0[1]*A[0][1]; Nx1 = g[0]*A[1][1] - g[1]*A[0][1]
    Ny0 = A[0][0]*e0[1] - A[1][0]*e0[0]; Ny1 = A[0][0]*g[1] - A[1][0]*g[0]
    if v['div'] == 'div': return Nx0/det, Nx1/det, Ny0/det, Ny1/det
    if v['div'] == 'inv': i = 1/det; return Nx0*i, Nx1*i, Ny0*i, Ny1*i
def score(cases, v):
    m = [0, 0]
    for ps, rs, c, r in cases:
        X0, X1, Y0, Y1 = lin(ps, rs, v)
        m[0] += X0 + X1*r == c[0]; m[1] += Y0 + Y1*r == c[1]
    return m
if __name__ == '__main__':
    for name, bits, seed in (('z6', 6, 6), ('z24', 24, 24), ('zg', None, 99)):
        cs = get(name, bits, seed=seed)
        for e0 in ('fillin', '2d', 'c', 'c2', 'h'):
            for g in ('e1-az', 'kk'):
                for div in ('div', 'inv'):
                    v = dict(e0=e0, g=g, div=div)
                    print(name, v, score(cs, v))
