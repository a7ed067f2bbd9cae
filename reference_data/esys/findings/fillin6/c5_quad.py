# quadratic coefficients: every combination of qa/qb/qc forms (sphere 3), linear part fixed
import math, itertools
from cases import get
from c3_rhs import E0, G, lin, n2
from c4_quad import root
def d3(a, b, o):
    t = [a[i]*b[i] for i in range(3)]
    if o == 0: return (t[0] + t[1]) + t[2]
    if o == 1: return t[0] + (t[1] + t[2])
    if o == 2: return (t[0] + t[2]) + t[1]
QA = {
 'a0': lambda V0, V1, p, rj: d3(V1, V1, 0) - 1,
 'a1': lambda V0, V1, p, rj: d3(V1, V1, 1) - 1,
 'a2': lambda V0, V1, p, rj: d3(V1, V1, 2) - 1,
 'axy': lambda V0, V1, p, rj: V1[0]*V1[0] + V1[1]*V1[1],
}
QB = {
 'b0': lambda V0, V1, p, rj: 2*d3(V0, V1, 0) - 2*d3(p, V1, 0) - 2*rj,
 'b1': lambda V0, V1, p, rj: 2*(d3(V0, V1, 0) - d3(p, V1, 0)) - 2*rj,
 'b2': lambda V0, V1, p, rj: 2*((d3(V0, V1, 0) - d3(p, V1, 0)) - rj),
 'b3': lambda V0, V1, p, rj: 2*d3([V0[i] - p[i] for i in range(3)], V1, 0) - 2*rj,
 'b4': lambda V0, V1, p, rj: 2*(d3([V0[i] - p[i] for i in range(3)], V1, 0) - rj),
 'b5': lambda V0, V1, p, rj: 2*d3(V0, V1, 0) - (2*d3(p, V1, 0) + 2*rj),
 'b6': lambda V0, V1, p, rj: (2*d3(V0, V1, 0) - 2*rj) - 2*d3(p, V1, 0),
 'b7': lambda V0, V1, p, rj: 2*d3(V0, V1, 1) - 2*d3(p, V1, 1) - 2*rj,
 'b8': lambda V0, V1, p, rj: 2*d3(V0, V1, 2) - 2*d3(p, V1, 2) - 2*rj,
 'b9': lambda V0, V1, p, rj: d3([2*V0[i] - 2*p[i] for i in range(3)], V1, 0) - 2*rj,
 'b10': lambda V0, V1, p, rj: 2*(V0[0]*V1[0] + V0[1]*V1[1]) - 2*(p[0]*V1[0] + p[1]*V1[1]) - 2*(p[2] + rj),
 'b11': lambda V0, V1, p, rj: (2*d3(V0, V1, 0) - 2*d3(p, V1, 0)) - 2*rj,
}
def W(V0, p): return [V0[i] - p[i] for i in range(3)]
QC = {
 'c0': lambda V0, V1, p, rj: ((d3(V0, V0, 0) + n2(p)) - 2*d3(p, V0, 0)) - rj*rj,
 'c1': lambda V0, V1, p, rj: (d3(V0, V0, 0) - 2*d3(p, V0, 0) + n2(p)) - rj*rj,
 'c2': lambda V0, V1, p, rj: d3(V0, V0, 0) + (n2(p) - 2*d3(p, V0, 0)) - rj*rj,
 'c3': lambda V0, V1, p, rj: d3(W(V0, p), W(V0, p), 0) - rj*rj,
 'c4': lambda V0, V1, p, rj: (d3(V0, V0, 0) + n2(p)) - (2*d3(p, V0, 0) + rj*rj),
 'c5': lambda V0, V1, p, rj: d3(V0, V0, 0) + (n2(p) - rj*rj) - 2*d3(p, V0, 0),
 'c6': lambda V0, V1, p, rj: (d3(V0, V0, 0) - rj*rj) + n2(p) - 2*d3(p, V0, 0),
 'c7': lambda V0, V1, p, rj: ((d3(V0, V0, 1) + n2(p)) - 2*d3(p, V0, 1)) - rj*rj,
 'c8': lambda V0, V1, p, rj: (d3(V0, V0, 0) + (n2(p) - rj*rj)) - 2*d3(p, V0, 0),
 'c9': lambda V0, V1, p, rj: d3(V0, V0, 0) - 2*d3(p, V0, 0) + (n2(p) - rj*rj),
}
if __name__ == '__main__':
    sets = [get('z6', 6, seed=6), get('z40', 40, seed=40), get('zg', None, seed=99)]
    pre = [[(lin(ps, rs, E0['seq1'], G['e1-az']), ps, rs, r) for ps, rs, c, r in C] for C in sets]
    res = []
    for (na, fa), (nb, fb), (nc, fc) in itertools.product(QA.items(), QB.items(), QC.items()):
        m = []
        for P in pre:
            k = 0
            for (X0, X1, Y0, Y1), ps, rs, r in P:
                V0 = [X0, Y0, 0.0]; V1 = [X1, Y1, 1.0]; p = ps[2]; rj = rs[2]
                try: rr = root(fa(V0, V1, p, rj), fb(V0, V1, p, rj), fc(V0, V1, p, rj))
                except ZeroDivisionError: rr = None
                k += rr == r
            m.append(k)
        res.append((sum(m), na, nb, nc, m))
    for t in sorted(res, reverse=True)[:20]: print(t)
