"""class a/none cases where the library's x is exact but r is not: error sizes vs quantities."""
from f7 import *
import pickle
from fractions import Fraction as F
allc = pickle.load(open('/tmp/f7/ex2.pkl', 'rb'))
n = 0
for c in allc['a'] + allc['none']:
    u1, v1, u2, v2, r1, r2, X, R, o = c
    ok, x, y, r = o
    if not (x == X and r != R): continue
    k1 = v1 + r1; k2 = v2 + r2; kk = k2 - k1
    n1 = u1*u1 + v1*v1; n2 = u2*u2 + v2*v2
    h = (n2 - r2*r2) - (n1 - r1*r1)
    al = h/(2*kk); be = -(u2-u1)/kk
    dbe = float((F(be) - F(-(u2-u1))/F(kk)))
    dr = F(r) - F(R)
    print('dr=%+.3g (2^%d) be=%.4f dbe=%+.2g X*dbe=%+.2g al=%.3f X=%.3f R=%.3f  v1 %.3f r1 %.3f v2 %.3f r2 %.3f u1 %.3f u2 %.3f kk %.3f' % (
        float(dr), math.frexp(abs(float(dr)))[1]-1, be, dbe, X*dbe, al, X, R, v1, r1, v2, r2, u1, u2, kk))
    n += 1
    if n > 30: break
