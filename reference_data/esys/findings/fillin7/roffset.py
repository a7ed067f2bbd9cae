"""r = c + ((al - c) + be*x) for various offsets c; per-case coverage."""
from f7 import *
import pickle, collections, itertools
allc = pickle.load(open('/tmp/f7/ex2.pkl', 'rb'))
cnt = collections.Counter(); N = 0
for c in allc['a'][:600] + allc['none'][:600]:
    u1, v1, u2, v2, r1, r2, X, R, o = c
    ok, x, y, r = o
    k1 = v1 + r1; k2 = v2 + r2; kk = k2 - k1
    h = (u2*u2+v2*v2-r2*r2) - (u1*u1+v1*v1-r1*r1)
    al = h/(2*kk); be = -(u2 - u1)/kk
    offs = {'v1': v1, 'v2': v2, '-r1': -r1, '-r2': -r2, 'k1': k1, 'k2': k2, 'u1': u1, 'u2': u2, '-u1': -u1, '-u2': -u2, 'v1-r1': v1 - r1}
    hits = set()
    for nm, cc in offs.items():
        if r == cc + ((al - cc) + be*x): hits.add(nm)
    for nm in hits: cnt[nm] += 1
    cnt[tuple(sorted(hits)) if len(hits) < 3 else 'many'] += 0
    if not hits: cnt['NONE'] += 1
    N += 1
print(N, sorted(cnt.items(), key=lambda t: -t[1])[:20])
