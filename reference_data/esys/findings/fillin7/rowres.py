"""class a: exact residual of the row at the library's (x, r), in ulps of r; vs errors of x and r."""
from f7 import *
import pickle
from fractions import Fraction as F
allc = pickle.load(open('/tmp/f7/ex2.pkl', 'rb'))
cs = allc['a'][:40]
for c in cs:
    u1, v1, u2, v2, r1, r2, X, R, o = c
    ok, x, y, r = o
    k1 = F(v1) + F(r1); k2 = F(v2) + F(r2); kk = k2 - k1
    h = (F(u2)**2 + F(v2)**2 - F(r2)**2) - (F(u1)**2 + F(v1)**2 - F(r1)**2)
    du = F(u2) - F(u1)
    rrow = (h - 2*du*F(x))/(2*kk)
    ur = math.ulp(R); ux = math.ulp(X) if X else 1e-300
    print('dx=%6.2f dr=%6.2f rowres=%7.3f  beta=%.3f dr/dx=%s' % (float((F(x)-F(X))/F(ux)), float((F(r)-F(R))/F(ur)), float((F(r) - rrow)/F(ur)), float(-du/kk),
          '%.3f' % float((F(r)-F(R))/(F(x)-F(X))) if x != X else '-'))
