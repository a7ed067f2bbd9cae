"""class 'a' (alpha exact, beta inexact): is r = al + be*x with the library's x? error statistics."""
from f7 import *
import pickle, collections
from fractions import Fraction as F
allc = pickle.load(open('/tmp/f7/ex2.pkl', 'rb'))
cs = allc['a'][:400]
cnt = collections.Counter()
for c in cs:
    u1, v1, u2, v2, r1, r2, X, R, o = c
    ok, x, y, r = o
    k1 = v1 + r1; k2 = v2 + r2; kk = k2 - k1
    n1 = u1*u1 + v1*v1; n2 = u2*u2 + v2*v2
    h = (n2 - r2*r2) - (n1 - r1*r1)
    al = h/(2*kk); be = -(u2 - u1)/kk; be2 = (u1 - u2)/kk
    cnt['r=al+be*x'] += (r == al + be*x)
    cnt['r=be*x+al'] += (r == be*x + al)
    cnt['r=(h-2du x)/(2kk)'] += (r == (h - 2*(u2-u1)*x)/(2*kk))
    cnt['r=(h/2-du x)/kk'] += (r == (h/2 - (u2-u1)*x)/kk)
    cnt['r=al-du*x/kk'] += (r == al - (u2-u1)*x/kk)
    cnt['r=al-(du/kk)*x'] += (r == al - (u2-u1)/kk*x)
    cnt['x exact'] += x == X
    cnt['r exact'] += r == R
print(len(cs), dict(cnt))
