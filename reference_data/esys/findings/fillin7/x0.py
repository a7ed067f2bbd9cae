"""cases with exact answer X = 0 (centre above Q): library r error, mirrored r error, in units of 2^-52*max-term sizes."""
from f7 import *
import pickle
from fractions import Fraction as F
allc = pickle.load(open('/tmp/f7/ex2.pkl', 'rb'))
cs = [c for c in allc['a'] + allc['none'] if c[6] == 0.0]
pickle.dump(cs, open('/tmp/f7/x0.pkl', 'wb'))
print(len(cs))
for c in cs[:25]:
    u1, v1, u2, v2, r1, r2, X, R, o = c
    om = lib(-u1, v1, -u2, v2, r1, r2)
    k1 = v1 + r1; k2 = v2 + r2; kk = k2 - k1
    be = -(u2 - u1)/kk
    h = (u2*u2+v2*v2-r2*r2) - (u1*u1+v1*v1-r1*r1)
    print('x=%g xm=%g  dr=%+.3g drm=%+.3g  (dr/2^-52=%+.1f) be=%.4f be^2=%.2f al=%.4f exact_al=%s kk=%.4f u1 %.4f u2 %.4f v1 %.4f v2 %.4f r1 %.4f r2 %.4f' % (
        o[1], om[1], o[3]-R, om[3]-R, (o[3]-R)/2**-52, be, be*be, h/(2*kk), h/(2*kk) == R, kk, u1, u2, v1, v2, r1, r2))
