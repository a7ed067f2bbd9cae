"""quadratic in t = x - u_i (origin at disc i's foot): y = ai + be*t, ai = r-value of the row at x = u_i."""
from f7 import *
import pickle, itertools, collections
sq = math.sqrt
def tq(c, ref, af, bf, cf, xf, rf):
    u1, v1, u2, v2, r1, r2 = c[:6]
    n1 = u1*u1 + v1*v1; n2 = u2*u2 + v2*v2
    k1 = v1 + r1; k2 = v2 + r2; kk = k2 - k1
    h = (n2 - r2*r2) - (n1 - r1*r1)
    al = h/(2*kk); be = -(u2 - u1)/kk
    u, v, rr = (u1, v1, r1) if ref == 1 else (u2, v2, r2)
    if af == 0: ai = al + be*u
    elif af == 1: ai = (h - 2*(u2 - u1)*u)/(2*kk)
    elif af == 2:   # row in disc-relative coords: 2du t + 2kk y = h_i, h_i = |p_j - p_i|^2 ... relative
        if ref == 1: du = u2 - u1; hi = (du*du + v2*v2 - r2*r2) - (v1*v1 - r1*r1)
        else: du = u1 - u2; hi = (du*du + v1*v1 - r1*r1) - (v2*v2 - r2*r2)
        kq = k2 - k1 if ref == 1 else k1 - k2
        ai = hi/(2*kq)
    A = 1 + be*be - be*be
    if bf == 0: B = 2*(ai - v)*be - 2*be*(ai + rr)
    else: B = 2*be*((ai - v) - (ai + rr))
    if cf == 0: C = (ai - v)*(ai - v) - (ai + rr)*(ai + rr)
    else: C = 0.0 + (ai - v)*(ai - v) - (ai + rr)*(ai + rr)
    d = B*B - 4*A*C
    if d < 0: return None
    s = sq(d)
    out = []
    for t in ((-B - s)/(2*A), (-B + s)/(2*A)):
        x = u + t if xf == 0 else t + u
        r = ai + be*t if rf == 0 else (al + be*x)
        if r > 0: out.append((r, x))
    return min(out) if out else None
if __name__ == '__main__':
    allc = pickle.load(open('/tmp/f7/ex2.pkl', 'rb'))
    res = []
    for V in itertools.product((1, 2), range(3), range(2), range(1), range(1), range(2)):
        sc = []
        for cl in ('a', 'none', 'ab'):
            nr = nx = 0
            for c in allc[cl][:300]:
                try: s = tq(c, *V)
                except ZeroDivisionError: s = None
                if s is None: continue
                nr += s[0] == c[8][3]; nx += s[1] == c[8][1]
            sc.append((nr, nx))
        res.append((sc, V))
    res.sort(key=lambda t: -t[0][0][0] - t[0][1][0])
    for r in res[:10]: print(r)
