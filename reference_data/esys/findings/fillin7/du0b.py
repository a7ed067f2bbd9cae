"""du=0,u=0: inspect misfits of W = (al+r1)^2 - (al-v1)^2."""
from f7 import *
import pickle
sq = math.sqrt
cases = pickle.load(open('/tmp/f7/du0u0.pkl', 'rb'))
n = 0
for u, v1, _, v2, r1, r2, o in cases:
    ok, x, y, r = o
    al = r
    W = (al+r1)*(al+r1) - (al-v1)*(al-v1)
    if -sq(W) == x: continue
    # implied W interval: find float W' with -sqrt(W') == x
    Wl = x*x
    cand = [Wl]
    for k in range(1, 200):
        cand.append(math.nextafter(cand[-1], 0) if False else None)
    # search neighbourhood
    w = W; steps = 0
    lo = W; 
    # step in ulps of W
    found = []
    for d in range(-200, 201):
        ww = W + d*math.ulp(W)
        if -sq(ww) == x: found.append(d)
    Wex = (mpmath.mpf(al)+r1)**2 - (mpmath.mpf(al)-v1)**2
    print('al=%.6g v1=%.4g r1=%.4g v2=%.4g r2=%.4g W=%.6g  needed dW ulps %s  exactW-W ulps %.2f  (al+r1)^2=%.4g  kk=%.4g' % (al, v1, r1, v2, r2, W, (found[0], found[-1]) if found else None, float((Wex - W)/math.ulp(W)), (al+r1)**2, (v2+r2)-(v1+r1)))
    n += 1
    if n > 25: break
