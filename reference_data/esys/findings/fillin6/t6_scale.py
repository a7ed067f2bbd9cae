# scale all inputs by 2^k: library success and bits vs cand (looks for NearZero tests)
import random, collections
from common import *
from cand import fillinwp
rng = random.Random(7)
base = [case_z(rng) for _ in range(150)]
for k in (-60, -40, -30, -26, -24, -20, -16, -12, -8, 0, 20, 60, 120):
    s = 2.0**k; c_ = collections.Counter()
    for ps, rs in base:
        ps2 = [[x*s for x in p] for p in ps]; rs2 = [x*s for x in rs]
        for Q, N in (((0, 0, 0), (0, 0, 1.0)), ((0, 0, 0), (1.0, 0, 0)), ((0, 0, 0), (0, -1.0, 0))):
            P3 = ps2 if N[2] else ([[p[2], p[0], p[1]] for p in ps2] if N[0] else [[p[1], -p[2], p[0]] for p in ps2])
            ok, c, r = call(P3, rs2, Q, N)
            o = fillinwp(P3, rs2, Q, N)
            c_['lib'] += ok; c_['cand'] += o is not None
            c_['bit'] += bool(ok and o and o[1] == r and all(o[0][i] == c[i] for i in range(3)))
    print(k, dict(c_))
