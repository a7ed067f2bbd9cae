"""du=0,u=0: which perturbation (i,j ulps) of alpha in (a+r1)^2 - (b-v1)^2 reproduces x? + compare to reciprocal alpha."""
from f7 import *
import pickle, collections
sq = math.sqrt
cases = pickle.load(open('/tmp/f7/du0u0.pkl', 'rb'))
cnt = collections.Counter(); tot = 0
for u, v1, _, v2, r1, r2, o in cases:
    ok, x, y, r = o
    k1 = v1 + r1; k2 = v2 + r2; kk = k2 - k1
    h = (v2*v2 - r2*r2) - (v1*v1 - r1*r1)
    W = (r+r1)*(r+r1) - (r-v1)*(r-v1)
    if -sq(W) == x: continue
    tot += 1
    ul = math.ulp(r)
    fits = []
    for i in range(-3, 4):
        for j in range(-3, 4):
            a = r + i*ul; b = r + j*ul
            W = (a+r1)*(a+r1) - (b-v1)*(b-v1)
            if W >= 0 and -sq(W) == x: fits.append((i, j))
    rec = h*(1/(2*kk))
    ex = mpmath.mpf(h)/(2*kk)
    print(fits, 'rec-r=%d' % round((rec - r)/ul), 'r-exact=%.2f ulp' % float((r - ex)/ul), 'i=j:', [f for f in fits if f[0] == f[1]])
    for f in fits: cnt[f] += 1
print(tot, cnt.most_common(10))
