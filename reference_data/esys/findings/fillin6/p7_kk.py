# the degenerate case z_j + r_j == z_1 + r_1 (plane z=0): qa = 0 in cand.py; what does the library do?
import random, collections, math
from common import oracle
from cand import fillinwp
random.seed(10)
for eps in (0.0, 1e-12, 1e-9, 4e-9, 6e-9, 1e-8, 2e-8, 1e-7, 1e-5):
    cnt = collections.Counter()
    for it in range(200):
        ps = [[round(random.uniform(-1, 1), 10), round(random.uniform(-1, 1), 10), 0] for _ in range(3)]
        rs = [round(random.uniform(0.1, 0.4), 10) for _ in range(3)]
        K = 0.75
        for j in range(3): ps[j][2] = K - rs[j]
        ps[1][2] += eps; ps[2][2] -= eps*random.choice((0.5, 1, 2))
        if min(p[2] - r for p, r in zip(ps, rs)) <= 0: continue
        ok, c, r = oracle.fillinwp3(ps[0], ps[1], ps[2], [0, 0, 0], [0, 0, 1.0], *rs)
        o = fillinwp(ps, rs, [0, 0, 0], [0, 0, 1.0])
        cnt['n'] += 1; cnt['lib_ok'] += ok; cnt['cand_ok'] += o is not None; cnt['dec'] += ok == (o is not None)
        if ok and o: cnt['bit'] += o[1] == r and list(o[0]) == list(c)
        if ok and not math.isfinite(r): cnt['lib_inf'] += 1
        if ok and it < 3 and eps == 0: print('  ex', c, r, o)
    print(eps, dict(cnt))
