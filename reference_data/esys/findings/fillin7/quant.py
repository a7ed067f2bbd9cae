"""class a: quantisation step of the library's errors (largest 2^k dividing r_lib - R, x_lib - X) vs sizes."""
from f7 import *
import pickle
from fractions import Fraction as F
allc = pickle.load(open('/tmp/f7/ex2.pkl', 'rb'))
def step(d):
    d = F(d)
    if d == 0: return None
    k = 0
    # find largest power of two g with d/g integer
    num, den = d.numerator, d.denominator
    e = 0
    while num % 2 == 0: num //= 2; e += 1
    while den % 2 == 0: den //= 2; e -= 1
    return e
for c in allc['a'][:40]:
    u1, v1, u2, v2, r1, r2, X, R, o = c
    ok, x, y, r = o
    k1 = v1 + r1; k2 = v2 + r2; kk = k2 - k1
    er = step(F(r) - F(R)); ex = step(F(x) - F(X))
    lg = lambda z: math.frexp(abs(z))[1] - 53 if z else None   # exponent of ulp(z)
    al = ((u2*u2+v2*v2-r2*r2)-(u1*u1+v1*v1-r1*r1))/(2*kk)
    print('r step 2^%s (ulpR 2^%d) x step 2^%s (ulpX 2^%s) | ulp exps: k1 %d k2 %d v1 %d v2 %d al+r1 %d al+r2 %d al-v1 %d al-v2 %d u1 %s u2 %s beta %.3f al %.3f X %.3f R %.3f' % (
        er, lg(R), ex, lg(X), lg(k1), lg(k2), lg(v1), lg(v2), lg(al+r1), lg(al+r2), lg(al-v1), lg(al-v2), lg(u1), lg(u2), -(u2-u1)/kk, al, X, R))
