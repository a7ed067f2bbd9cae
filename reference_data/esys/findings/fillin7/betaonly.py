"""class a: exact arithmetic except beta = -du/kk rounded (and variants of what is rounded); compare to library."""
from f7 import *
import pickle, collections
m = mpmath.mpf
allc = pickle.load(open('/tmp/f7/ex2.pkl', 'rb'))
cnt = collections.Counter()
N = 0
for c in allc['a'][:300]:
    u1, v1, u2, v2, r1, r2, X, R, o = c
    ok, x, y, r = o
    k1 = v1 + r1; k2 = v2 + r2; kk = k2 - k1
    n1 = u1*u1 + v1*v1; n2 = u2*u2 + v2*v2
    h = (n2 - r2*r2) - (n1 - r1*r1)
    al = m(h)/(2*kk)
    for bn, be in (('b', m(-(u2 - u1)/kk)), ('b2', m(-(2*(u2-u1))/(2*kk))), ('bhalf', 2*m(-(u2-u1)/(2*kk))), ('brec', -m(u2-u1)*m(1/kk))):
        for i, (u, v, rr) in enumerate(((u1, v1, r1), (u2, v2, r2))):
            kq = v + rr
            # (x-u)^2 - kq(2al + 2be x + rr - v) = 0 ; monic: x^2 + Bx + C
            B = -2*u - 2*kq*be; C = u*u - kq*(2*al + rr - v)
            d = B*B - 4*C
            if d < 0: continue
            s = mpmath.sqrt(d)
            sols = []
            for xx in ((-B - s)/2, (-B + s)/2):
                rrr = al + be*xx
                if rrr > 0: sols.append((rrr, xx))
            if not sols: continue
            rr_, xx_ = min(sols)
            cnt[(bn, i+1, 'x')] += float(xx_) == x
            cnt[(bn, i+1, 'r')] += float(rr_) == r
    N += 1
print(N, sorted(cnt.items()))
