"""X = 0 exact-answer cases (centre exactly above Q): is the library's r error odd under u -> -u mirroring?"""
from f7 import *
import pickle, collections
cs = pickle.load(open('/tmp/f7/x0.pkl', 'rb'))
cnt = collections.Counter()
for c in cs:
    u1, v1, u2, v2, r1, r2, X, R, o = c
    om = lib(-u1, v1, -u2, v2, r1, r2)
    d, dm = o[3] - R, om[3] - R
    xo, xm = o[1], om[1]
    if d == 0 and dm == 0: k = 'both exact'
    elif d == -dm: k = 'dr odd (dr_m = -dr != 0)'
    elif d == dm: k = 'dr even'
    else: k = 'other'
    cnt[k] += 1
    cnt['x: ' + ('both 0' if xo == 0 and xm == 0 else 'x_m = -x' if xm == -xo else 'x_m = x' if xm == xo else 'other')] += 1
print(len(cs), dict(cnt))
