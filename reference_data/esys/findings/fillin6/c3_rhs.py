# right-hand-side variants (e0: constant part, g: r-coefficient) for the 2x2 Cramer solve, library r plugged in
import math, itertools
from cases import get
def n2(p): return (p[0]*p[0] + p[1]*p[1]) + p[2]*p[2]
def n2xy(p): return p[0]*p[0] + p[1]*p[1]
E0 = {
 'fillin': lambda p1, r1, pj, rj: 0.5*(((r1*r1 - rj*rj) - n2(p1)) + n2(pj)),
 '2d':     lambda p1, r1, pj, rj: 0.5*((n2(pj) - (rj*rj - r1*r1)) - n2(p1)),
 'c':      lambda p1, r1, pj, rj: 0.5*((n2(pj) - rj*rj) - (n2(p1) - r1*r1)),
 'nn':     lambda p1, r1, pj, rj: 0.5*((n2(pj) - n2(p1)) - (rj*rj - r1*r1)),
 'nn2':    lambda p1, r1, pj, rj: 0.5*((n2(pj) - n2(p1)) + (r1*r1 - rj*rj)),
 'nnd':    lambda p1, r1, pj, rj: 0.5*((n2(pj) - n2(p1)) - (rj - r1)*(rj + r1)),
 'nnd2':   lambda p1, r1, pj, rj: 0.5*((n2(pj) - n2(p1)) + (r1 - rj)*(r1 + rj)),
 'seq1':   lambda p1, r1, pj, rj: 0.5*(((n2(pj) - n2(p1)) - rj*rj) + r1*r1),
 'seq2':   lambda p1, r1, pj, rj: 0.5*(((n2(pj) - rj*rj) - n2(p1)) + r1*r1),
 'seq3':   lambda p1, r1, pj, rj: 0.5*(((n2(pj) + r1*r1) - n2(p1)) - rj*rj),
 'seq4':   lambda p1, r1, pj, rj: 0.5*(((r1*r1 - n2(p1)) + n2(pj)) - rj*rj),
 'seq5':   lambda p1, r1, pj, rj: 0.5*(((n2(pj) + r1*r1) - rj*rj) - n2(p1)),
 'xyz':    lambda p1, r1, pj, rj: 0.5*((((pj[0]*pj[0] - p1[0]*p1[0]) + (pj[1]*pj[1] - p1[1]*p1[1])) + (pj[2]*pj[2] - p1[2]*p1[2])) - (rj*rj - r1*r1)),
 'xy_k':   lambda p1, r1, pj, rj: 0.5*((n2xy(pj) - (rj*rj - pj[2]*pj[2])) - (n2xy(p1) - (r1*r1 - p1[2]*p1[2]))),
 'xy_k2':  lambda p1, r1, pj, rj: 0.5*((n2xy(pj) + (pj[2]*pj[2] - rj*rj)) - (n2xy(p1) + (p1[2]*p1[2] - r1*r1))),
 'xy_kd':  lambda p1, r1, pj, rj: 0.5*((n2xy(pj) + (pj[2] - rj)*(pj[2] + rj)) - (n2xy(p1) + (p1[2] - r1)*(p1[2] + r1))),
 'xy_kd2': lambda p1, r1, pj, rj: 0.5*((n2xy(pj) - n2xy(p1)) + ((pj[2] - rj)*(pj[2] + rj) - (p1[2] - r1)*(p1[2] + r1))),
}
G = {
 'e1-az': lambda p1, r1, pj, rj: (r1 - rj) - (pj[2] - p1[2]),
 '-kk':   lambda p1, r1, pj, rj: (p1[2] + r1) - (pj[2] + rj),
 '-kk2':  lambda p1, r1, pj, rj: -((pj[2] + rj) - (p1[2] + r1)),
 '-kk3':  lambda p1, r1, pj, rj: (r1 - rj) + (p1[2] - pj[2]),
 '-kk4':  lambda p1, r1, pj, rj: (p1[2] - pj[2]) + (r1 - rj),
 '-kk5':  lambda p1, r1, pj, rj: -((pj[2] - p1[2]) + (rj - r1)),
 '-kk6':  lambda p1, r1, pj, rj: -((pj[2] - p1[2]) - (r1 - rj)),
}
def lin(ps, rs, fe, fg):
    p1 = ps[0]; r1 = rs[0]
    a = [[pj[i] - p1[i] for i in range(3)] for pj in ps[1:]]
    e0 = [fe(p1, r1, pj, rj) for pj, rj in zip(ps[1:], rs[1:])]
    g = [fg(p1, r1, pj, rj) for pj, rj in zip(ps[1:], rs[1:])]
    det = a[0][0]*a[1][1] - a[1][0]*a[0][1]
    Nx0 = e0[0]*a[1][1] - e0[1]*a[0][1]; Nx1 = g[0]*a[1][1] - g[1]*a[0][1]
    Ny0 = a[0][0]*e0[1] - a[1][0]*e0[0]; Ny1 = a[0][0]*g[1] - a[1][0]*g[0]
    return Nx0/det, Nx1/det, Ny0/det, Ny1/det
if __name__ == '__main__':
    from common import case_z
    cs = get('zg', None, seed=99)
    cs40 = get('z40', 40, seed=40)
    res = []
    for (ne, fe), (ng, fg) in itertools.product(E0.items(), G.items()):
        m = [0, 0, 0, 0, 0]
        for ps, rs, c, r in cs:
            X0, X1, Y0, Y1 = lin(ps, rs, fe, fg)
            m[0] += X0 + X1*r == c[0]; m[1] += Y0 + Y1*r == c[1]
        for ps, rs, c, r in cs40:
            X0, X1, Y0, Y1 = lin(ps, rs, fe, fg)
            m[2] += X0 + X1*r == c[0]; m[3] += Y0 + Y1*r == c[1]
        res.append((m[0] + m[1] + m[2] + m[3], ne, ng, m[:4]))
    for t in sorted(res, reverse=True)[:25]: print(t)
