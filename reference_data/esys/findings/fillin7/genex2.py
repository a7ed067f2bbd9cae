"""Like genex.py 'any' but classify: which of alpha=h/(2kk), beta=du/kk is exactly representable.
writes /tmp/f7/ex2.pkl dict class->cases, class in {'ab','a','b','none'} (listing the exact ones)."""
from genex import *
from fractions import Fraction as F
def isdy(q):  # dyadic with few bits?
    d = q.denominator
    return d & (d-1) == 0
random.seed(12)
allc = {}
for seed in range(40):
    cs = gen('any', 0.0, 300, 100+seed)
    for c in cs:
        u1, v1, u2, v2, r1, r2, X, R, o = c
        k1 = F(v1) + F(r1); k2 = F(v2) + F(r2); kk = k2 - k1
        h = (F(u2)**2 + F(v2)**2 - F(r2)**2) - (F(u1)**2 + F(v1)**2 - F(r1)**2)
        a = isdy(h/(2*kk)); b = isdy(F(u2) - F(u1)) and isdy((F(u2)-F(u1))/kk)
        cl = ('a' if a else '') + ('b' if b else '') or 'none'
        allc.setdefault(cl, []).append(c)
    if all(len(allc.get(k, [])) >= 300 for k in ('a', 'b', 'none', 'ab')): break
pickle.dump(allc, open('/tmp/f7/ex2.pkl', 'wb'))
for k, v in allc.items():
    print(k, len(v), 'r exact', sum(c[8][3] == c[7] for c in v), 'x exact', sum(c[8][1] == c[6] for c in v))
