"""second root by Vieta or by -B/A - x1 (non-covariant under u -> -u). coefficient families: naive (ref 1/2), twopar."""
from f7 import *
import pickle, itertools, collections
sq = math.sqrt
def coeffs(fam, u1, v1, u2, v2, r1, r2):
    n1 = u1*u1 + v1*v1; n2 = u2*u2 + v2*v2
    k1 = v1 + r1; k2 = v2 + r2; kk = k2 - k1
    h = (n2 - r2*r2) - (n1 - r1*r1)
    al = h/(2*kk); be = -(u2 - u1)/kk
    if fam in (1, 2):
        u, v, rr = (u1, v1, r1) if fam == 1 else (u2, v2, r2)
        A = 1 + be*be - be*be
        B = 2*(-u + (al - v)*be) - 2*be*(al + rr)
        C = u*u + (al - v)*(al - v) - (al + rr)*(al + rr)
    else:
        c1 = n1 - r1*r1; c2 = n2 - r2*r2
        A = kk; B = -2*(k2*u1 - k1*u2); C = k2*c1 - k1*c2
    return A, B, C, al, be
def roots(mode, A, B, C):
    d = B*B - 4*A*C
    if d < 0: return []
    s = sq(d)
    if mode == 'std': return [(-B - s)/(2*A), (-B + s)/(2*A)]
    if mode == 'vieta-': x1 = (-B - s)/(2*A); return [x1, C/(A*x1) if x1 else float('nan')]
    if mode == 'vieta+': x1 = (-B + s)/(2*A); return [C/(A*x1) if x1 else float('nan'), x1]
    if mode == 'sum-': x1 = (-B - s)/(2*A); return [x1, -B/A - x1]
    if mode == 'sum+': x1 = (-B + s)/(2*A); return [-B/A - x1, x1]
    if mode == 'q-': q = -0.5*(B + s); return [q/A, C/q]
    if mode == 'q+': q = -0.5*(B - s); return [C/q, q/A]
    if mode == 'q-b': q = (-B - s)/2; return [q/A, C/q]
    if mode == 'q+b': q = (-B + s)/2; return [C/q, q/A]
def solve(fam, mode, sel, *a):
    A, B, C, al, be = coeffs(fam, *a)
    xs = roots(mode, A, B, C)
    out = []
    for x in xs:
        if x != x: continue
        r = al + be*x
        if r > 0: out.append((r, x))
    if not out: return None
    return min(out) if sel == 0 else min(out, key=lambda t: (t[0], -t[1]))
if __name__ == '__main__':
    allc = pickle.load(open('/tmp/f7/ex2.pkl', 'rb'))
    res = []
    for fam, mode in itertools.product((1, 2, 3), ('std', 'vieta-', 'vieta+', 'sum-', 'sum+', 'q-', 'q+', 'q-b', 'q+b')):
        sc = []
        for cl in ('a', 'none'):
            nr = nx = 0
            for c in allc[cl][:300]:
                u1, v1, u2, v2, r1, r2, X, R, o = c
                try: s = solve(fam, mode, 0, u1, v1, u2, v2, r1, r2)
                except ZeroDivisionError: s = None
                if s is None: continue
                nr += s[0] == o[3]; nx += s[1] == o[1]
            sc.append((nr, nx))
        res.append((sc, fam, mode))
    for r in sorted(res, key=lambda t: -t[0][0][0] - t[0][1][0]): print(r)
