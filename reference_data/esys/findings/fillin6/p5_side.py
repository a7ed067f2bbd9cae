# the side rule: put one sphere's centre at z = h (small, zero, negative) with the plane z = 0
import random
from common import *
from cand import fillinwp
rng = random.Random(5)
import collections
res = collections.Counter()
for trial in range(400):
    ps, rs = case_z(rng, bits=20)
    j = trial % 3
    for h in (0.05, 1e-300, 0.0, -0.0, -1e-300, -0.05):
        ps2 = [list(p) for p in ps]; ps2[j][2] = h
        for N in ((0, 0, 1.0), (0, 0, -1.0)):
            ok, c, r = call(ps2, rs, (0, 0, 0), N)
            o = fillinwp(ps2, rs, (0, 0, 0), N, {'r': 'local'})
            key = (j, h, N[2], ok, o is not None)
            if ok and o: key += (o[1] == r and all(o[0][i] == c[i] for i in range(3)),)
            res[key] += 1
for k in sorted(res, key=str): print(k, res[k])
