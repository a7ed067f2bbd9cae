"""du=0,u=0 misfits: where does the library's implied W = x^2 lie relative to exact quantities?"""
from f7 import *
import pickle
sq = math.sqrt
cases = pickle.load(open('/tmp/f7/du0u0.pkl', 'rb'))
m = mpmath.mpf
for u, v1, _, v2, r1, r2, o in cases:
    ok, x, y, r = o
    a = r
    W = (a+r1)*(a+r1) - (a-v1)*(a-v1)
    if -sq(W) == x: continue
    found = [W + d*math.ulp(W) for d in range(-300, 301) if -sq(W + d*math.ulp(W)) == x]
    lo, hi = found[0], found[-1]
    k1 = v1 + r1; k2 = v2 + r2
    atrue = (m(v2)**2 - m(r2)**2 - m(v1)**2 + m(r1)**2)/(2*(m(k2)-m(k1)))
    def Wof(al, v, rr): return (al+rr)**2 - (al-v)**2
    ul = math.ulp(W)
    cands = {'W(a_true,1)': Wof(atrue, v1, r1), 'W(a_rnd,1)': Wof(m(a), v1, r1), 'W(a_true,2)': Wof(atrue, v2, r2), 'W(a_rnd,2)': Wof(m(a), v2, r2)}
    print('need [%+.1f,%+.1f]' % ((lo - W)/ul, (hi - W)/ul), ' '.join('%s %+.2f' % (k, float((v - W)/ul)) for k, v in cands.items()), ' (a+r1)^2/W=%.1f' % ((a+r1)**2/W))
