"""which disc i gives r = v_i + ((al - v_i) + be*x): correlate with features."""
from f7 import *
import pickle, collections
allc = pickle.load(open('/tmp/f7/ex2.pkl', 'rb'))
cnt = collections.Counter()
for c in allc['a'][:600] + allc['none'][:600]:
    u1, v1, u2, v2, r1, r2, X, R, o = c
    ok, x, y, r = o
    k1 = v1 + r1; k2 = v2 + r2; kk = k2 - k1
    h = (u2*u2+v2*v2-r2*r2) - (u1*u1+v1*v1-r1*r1)
    al = h/(2*kk); be = -(u2 - u1)/kk
    m1 = r == v1 + ((al - v1) + be*x); m2 = r == v2 + ((al - v2) + be*x)
    if m1 == m2: continue
    e = exact(u1, v1, u2, v2, r1, r2)
    xo = float(e[1][1]) if len(e) > 1 else None
    feat = ('kk>0' if kk > 0 else 'kk<0', 'be>0' if be > 0 else 'be<0', 'X<Xo' if xo is not None and X < xo else 'X>Xo')
    cnt[(1 if m1 else 2,) + feat] += 1
for k, v in sorted(cnt.items()): print(k, v)
