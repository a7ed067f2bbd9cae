"""mirror u->-u (D fixed) and disc swap on exact-answer classes: bit identity counts and ulp differences."""
from f7 import *
import pickle, collections
allc = pickle.load(open('/tmp/f7/ex2.pkl', 'rb'))
for cl in ('a', 'none'):
    cs = allc[cl][:300]
    cnt = collections.Counter()
    for c in cs:
        u1, v1, u2, v2, r1, r2, X, R, o = c
        om = lib(-u1, v1, -u2, v2, r1, r2)
        os_ = lib(u2, v2, u1, v1, r2, r1)
        oms = lib(-u2, v2, -u1, v1, r2, r1)
        od = lib(u1, v1, u2, v2, r1, r2, D=(-1.0, 0.0))
        odm = lib(-u1, v1, -u2, v2, r1, r2, D=(-1.0, 0.0))
        cnt['mirror r same'] += om[3] == o[3]; cnt['mirror x neg'] += om[1] == -o[1]
        cnt['swap r same'] += os_[3] == o[3]; cnt['swap x same'] += os_[1] == o[1]
        cnt['mirror+swap r same'] += oms[3] == o[3]
        cnt['D-: r same as orig'] += od[3] == o[3]; cnt['D-: r same as mirror'] += od[3] == om[3]
        cnt['D- mirrored: r same as orig'] += odm[3] == o[3]
        cnt['lib exact r'] += o[3] == R; cnt['mirror exact r'] += om[3] == R
        cnt['either exact r'] += (o[3] == R or om[3] == R)
        cnt['same geometric root'] += abs(om[3] - o[3]) < 1e-9
    print(cl, len(cs), dict(cnt))
