"""du=0 with u != 0 (same v, r as du0u0 cases): forms of x built from W=(a+r1)^2-(a-v1)^2."""
from f7 import *
import pickle, random
sq = math.sqrt
base = pickle.load(open('/tmp/f7/du0u0.pkl', 'rb'))
random.seed(3)
cases = []
for _, v1, _, v2, r1, r2, o0 in base:
    u = random.randint(-300, 300)*2.0**-8
    o = lib(u, v1, u, v2, r1, r2)
    if o[0]: cases.append((u, v1, u, v2, r1, r2, o, o0))
pickle.dump(cases, open('/tmp/f7/du0u.pkl', 'wb'))
sc = {}
def add(k, c): sc[k] = sc.get(k, 0) + c
for u, v1, _, v2, r1, r2, o, o0 in cases:
    ok, x, y, r = o
    a = r
    W = (a+r1)*(a+r1) - (a-v1)*(a-v1)
    add('u0 subset same x-u', (o0[1] == x - u))
    add('u - sqrt(W)', u - sq(W) == x)
    C = u*u + (a-v1)*(a-v1) - (a+r1)*(a+r1)
    B = -2*u
    d = B*B - 4*C
    if d >= 0:
        add('(-B - s)/2 naive C', (-B - sq(d))/2 == x)
    C2 = u*u + ((a-v1)*(a-v1) - (a+r1)*(a+r1))
    d = B*B - 4*C2
    if d >= 0: add('(-B - s)/2 C2', (-B - sq(d))/2 == x)
    C3 = (a-v1)*(a-v1) + u*u - (a+r1)*(a+r1)
    d = B*B - 4*C3
    if d >= 0: add('(-B - s)/2 C3', (-B - sq(d))/2 == x)
    d = B*B/4 - C
    if d >= 0: add('u - sqrt(u*u-C)', u - sq(d) == x)
    add('y==r', y == r)
for k, v in sc.items(): print(k, v, '/', len(cases))
