"""class a/none: is r = |M - p_i| - r_i with M = (x_lib, y), y = al + be*x_lib (or variants)?"""
from f7 import *
import pickle, collections
sq = math.sqrt
allc = pickle.load(open('/tmp/f7/ex2.pkl', 'rb'))
for cl in ('a', 'none', 'ab'):
    cnt = collections.Counter()
    for c in allc[cl][:300]:
        u1, v1, u2, v2, r1, r2, X, R, o = c
        ok, x, yl, r = o
        k1 = v1 + r1; k2 = v2 + r2; kk = k2 - k1
        n1 = u1*u1 + v1*v1; n2 = u2*u2 + v2*v2
        h = (n2 - r2*r2) - (n1 - r1*r1)
        al = h/(2*kk); be = -(u2 - u1)/kk
        ys = {'al+bex': al + be*x, '(h-2dux)/2kk': (h - 2*(u2-u1)*x)/(2*kk), 'r': r}
        for yn, y in ys.items():
            for i, (u, v, rr) in enumerate(((u1, v1, r1), (u2, v2, r2))):
                d = sq((x - u)*(x - u) + (y - v)*(y - v)) - rr
                cnt[(yn, i+1)] += d == r
                d2 = sq((u - x)*(u - x) + (v - y)*(v - y)) - rr
                cnt[(yn, i+1, 'b')] += d2 == r
    print(cl, sorted(cnt.items(), key=lambda t: -t[1])[:8])
