# p1 exactly on the plane, p2 and p3 below it: which N sign works? (orientation by p1 or by all)
import random, collections
from common import *
from cand import fillinwp
rng = random.Random(6); res = collections.Counter()
for trial in range(300):
    ps, rs = case_z(rng, bits=20)
    ps = [[p[0], p[1], -p[2]] for p in ps]; ps[0][2] = 0.0
    for N in ((0, 0, 1.0), (0, 0, -1.0)):
        ok, c, r = call(ps, rs, (0, 0, 0), N)
        o = fillinwp(ps, rs, (0, 0, 0), N)
        key = (N[2], ok, o is not None)
        if ok and o: key += (o[1] == r and all(o[0][i] == c[i] for i in range(3)),)
        res[key] += 1
for k in sorted(res, key=str): print(k, res[k])
