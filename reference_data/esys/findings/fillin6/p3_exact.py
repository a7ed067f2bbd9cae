# how far is the library from the correctly rounded answer on coarse dyadic inputs?
import random, collections
from common import *
from exact import *
for bits in (4, 6, 10, 24):
    rng = random.Random(4 + bits)
    hist = [collections.Counter() for _ in range(3)]; n = 0
    while n < 200:
        ps, rs = case_z(rng, bits=bits)
        ok, c, r = call(ps, rs, (0, 0, 0), (0, 0, 1))
        ex = exact_z(ps, rs)
        if not ok or ex is None: continue
        n += 1
        e = ex[0]
        for i, (a, b) in enumerate(((c[0], e[0]), (c[1], e[1]), (r, e[2]))):
            u = ulps(a, b); hist[i][0 if u == 0 else (1 if u <= 1 else (4 if u <= 4 else (64 if u <= 64 else 1e9)))] += 1
    print(bits, [sorted(h.items()) for h in hist])
