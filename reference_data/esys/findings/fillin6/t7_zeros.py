# exact-zero patterns of d_j = p_j - p_1 (grain_fits.md §2) and the singular pair cases (§3): library vs cand.py, bit for bit
import itertools, random, collections
from common import oracle
from cand import fillinwp
random.seed(8)
ENTS = [(j, c) for j in (1, 2) for c in range(3)]
tot = collections.Counter()
for sign in (1.0, -1.0):
    for axis in range(3):
        n = [0.0]*3; n[axis] = sign
        for k in (0, 1, 2, 3):
            for zs in itertools.combinations(ENTS, k):
                for eqr in (False, True):
                    for _ in range(25):
                        ps = [[random.uniform(0.2, 1.2) for _ in range(3)] for _ in range(3)]
                        rs = [random.uniform(0.1, 0.3) for _ in range(3)]
                        for p, r in zip(ps, rs): p[axis] = sign*max(p[axis], r + 0.01)
                        for j, c in zs: ps[j][c] = ps[0][c]
                        if eqr: rs[1] = rs[0]
                        Q = [random.choice((0.0, 0.5, -1.25)) for _ in range(3)]; Q[axis] = 0.0
                        for p in ps:
                            for i in range(3): p[i] += Q[i]
                        ok, c, r = oracle.fillinwp3(ps[0], ps[1], ps[2], Q, n, *rs)
                        o = fillinwp(ps, rs, Q, n)
                        tot['n'] += 1; tot['dec'] += ok == (o is not None); tot['lib_ok'] += ok
                        if ok and o: tot['bit'] += (o[1] == r and all(o[0][i] == c[i] for i in range(3)))
                        if ok != (o is not None): print('dec mismatch', sign, axis, zs, eqr, ok)
print(dict(tot))
