"""du = 0, u = 0 family: r = h/(2kk) exact; compare -x_lib with sqrt of candidate W forms (disc 1 or 2)."""
from f7 import *
import random, itertools, pickle
random.seed(7)
sq = math.sqrt
cases = []
g = 2.0**-8
while len(cases) < 300:
    u = 0.0
    v1 = random.randint(20, 400)*g; v2 = random.randint(20, 400)*g
    r1 = random.randint(5, 200)*g; r2 = random.randint(5, 200)*g
    if r1 >= v1 or r2 >= v2: continue
    o = lib(u, v1, u, v2, r1, r2)
    if not o[0]: continue
    cases.append((u, v1, u, v2, r1, r2, o))
pickle.dump(cases, open('/tmp/f7/du0u0.pkl', 'wb'))

def forms(v1, r1, v2, r2, al):
    k1 = v1 + r1; k2 = v2 + r2
    out = {}
    for name, (v, rr, k) in (('d1', (v1, r1, k1)), ('d2', (v2, r2, k2))):
        out[name+'sq'] = (al+rr)*(al+rr) - (al-v)*(al-v)
        out[name+'sq2'] = -((al-v)*(al-v) - (al+rr)*(al+rr))
        out[name+'fac'] = k*(2*al + rr - v)
        out[name+'fac2'] = k*((al+rr) + (al - v))
        out[name+'fac3'] = (2*al*k) - (v*v - rr*rr)
        out[name+'fac4'] = 2*al*k - (v - rr)*(v+rr)
        out[name+'fac5'] = 2*k*al - v*v + rr*rr
        out[name+'fac6'] = (2*k*al - v*v) + rr*rr
        out[name+'fac7'] = al*(2*k) - (v*v - rr*rr)
        out[name+'fac8'] = 2*(al*k) - (v*v - rr*rr)
        out[name+'fac9'] = (rr*rr - v*v) + 2*al*k
    return out

h_forms = {
 'h1': lambda v1, r1, v2, r2: ((v2*v2 - r2*r2) - (v1*v1 - r1*r1)) / (2*((v2+r2)-(v1+r1))),
}
score = {}
for u, v1, _, v2, r1, r2, o in cases:
    ok, x, y, r = o
    # exact alpha
    e = exact(u, v1, u, v2, r1, r2)
    al = r
    for n, W in forms(v1, r1, v2, r2, al).items():
        for sv, xs in (('-s/2*2', -sq(4*W)/2) if W >= 0 else ('x', None), ('-s', -sq(W)) if W >= 0 else ('x', None)):
            score.setdefault(n+sv, 0)
            score[n+sv] += (xs == x)
for k, v in sorted(score.items(), key=lambda t: -t[1])[:20]: print(k, v, '/', len(cases))
# how far off: ulps of x vs exact
import statistics
errs = [ulps(o[1], exact(u, v1, u, v2, r1, r2)[0][1]) for u, v1, _, v2, r1, r2, o in cases]
print('x err ulps vs exact: max', max(map(abs, errs)), 'exact count', sum(e == 0 for e in errs))
