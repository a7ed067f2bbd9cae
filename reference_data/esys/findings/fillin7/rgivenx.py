"""r as a function of the library's own x: r = v + ((al - v) + be*x) and variants, disc 1 or 2."""
from f7 import *
import pickle, collections
allc = pickle.load(open('/tmp/f7/ex2.pkl', 'rb'))
for cl in ('a', 'none'):
    cnt = collections.Counter()
    for c in allc[cl][:600]:
        u1, v1, u2, v2, r1, r2, X, R, o = c
        ok, x, y, r = o
        k1 = v1 + r1; k2 = v2 + r2; kk = k2 - k1
        h = (u2*u2+v2*v2-r2*r2) - (u1*u1+v1*v1-r1*r1)
        al = h/(2*kk); be = -(u2 - u1)/kk
        for i, (u, v, rr) in enumerate(((u1, v1, r1), (u2, v2, r2))):
            cnt[('v+((al-v)+be*x)', i+1)] += r == v + ((al - v) + be*x)
            cnt[('(v+(al-v))+be*x', i+1)] += r == (v + (al - v)) + be*x
            cnt[('v+((al-v)+x*be)', i+1)] += r == v + ((al - v) + x*be)
            cnt[('((al-v)+be*x)+v', i+1)] += r == ((al - v) + be*x) + v
        cnt['al+be*x'] += r == al + be*x
        cnt['either disc'] += (r == v1 + ((al - v1) + be*x)) or (r == v2 + ((al - v2) + be*x))
    print(cl, sorted(cnt.items(), key=lambda t: -t[1]))
