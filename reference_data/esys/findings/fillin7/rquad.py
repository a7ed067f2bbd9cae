"""r from an r-quadratic: x = (r - al)/be substituted and multiplied by be^2:
(r - al - be*u)^2 + be^2((r - v)^2 - (r + rr)^2) = 0, various expansions. r only."""
from f7 import *
import pickle, itertools, collections
sq = math.sqrt
def rq(c, ref, bf, cf, af):
    u1, v1, u2, v2, r1, r2 = c[:6]
    n1 = u1*u1 + v1*v1; n2 = u2*u2 + v2*v2
    k1 = v1 + r1; k2 = v2 + r2; kk = k2 - k1
    h = (n2 - r2*r2) - (n1 - r1*r1)
    al = h/(2*kk); be = -(u2 - u1)/kk
    u, v, rr = (u1, v1, r1) if ref == 1 else (u2, v2, r2)
    bb = be*be
    g = al + be*u
    A = [1 + bb - bb, (1 + bb) - bb, 1.0][af]
    if bf == 0: B = -2*g - 2*bb*v - 2*bb*rr
    elif bf == 1: B = -2*g - 2*bb*(v + rr)
    elif bf == 2: B = -2*(g + bb*v + bb*rr)
    elif bf == 3: B = -2*(g + bb*(v + rr))
    elif bf == 4: B = -2*g + bb*(-2*v) - bb*(2*rr)
    elif bf == 5: B = 2*(-g - bb*v - bb*rr)
    if cf == 0: C = g*g + bb*v*v - bb*rr*rr
    elif cf == 1: C = g*g + bb*(v*v - rr*rr)
    elif cf == 2: C = g*g + bb*(v*v) - bb*(rr*rr)
    elif cf == 3: C = g*g + (bb*v*v - bb*rr*rr)
    elif cf == 4: C = g*g + bb*((v - rr)*(v + rr))
    d = B*B - 4*A*C
    if d < 0: return None
    s = sq(d)
    rs = [r for r in ((-B - s)/(2*A), (-B + s)/(2*A)) if r > 0]
    return min(rs) if rs else None
allc = pickle.load(open('/tmp/f7/ex2.pkl', 'rb'))
res = []
for V in itertools.product((1, 2), range(6), range(5), range(3)):
    sc = []
    for cl in ('a', 'none', 'ab'):
        nr = 0
        for c in allc[cl][:300]:
            try: r = rq(c, *V)
            except ZeroDivisionError: r = None
            nr += r == c[8][3]
        sc.append(nr)
    res.append((sc, V))
res.sort(key=lambda t: -t[0][0] - t[0][1])
for r in res[:12]: print(r)
