# test cand.py on axis normals with various Q
import random
from common import *
from cand import fillinwp
def perm(v, pm): return [v[pm[i]] for i in range(3)]
def run(label, pm, sign, Q, n=200, bits=None, seed=1):
    rng = random.Random(seed)
    k = dict(ok=0, lib_ok=0, dec=0, r=0, all=0)
    N = [0.0, 0.0, 0.0]; N[pm.index(2)] = sign
    for _ in range(n):
        ps, rs = case_z(rng, bits=bits)
        # plane z=0 -> plane on axis pm.index(2); spheres on the side of sign
        ps = [[p[0], p[1], p[2]*sign] for p in ps]
        ps = [perm(p, pm) for p in ps]; ps = [[p[i] + Q[i] for i in range(3)] for p in ps]
        ok, c, r = call(ps, rs, Q, N)
        o = fillinwp(ps, rs, Q, N)
        k['lib_ok'] += ok; k['dec'] += ok == (o is not None)
        if ok and o:
            k['ok'] += 1; k['r'] += o[1] == r; k['all'] += (o[1] == r and all(o[0][i] == c[i] for i in range(3)))
    print(f"{label:30s} {k}")
for Q in ((0.0, 0.0, 0.0), (10.0, 20.0, 10.0), (-1.5, 0.0, 2.0), (0.3, -0.7, 0.11)):
    for pm, nm in (((0, 1, 2), 'z'), ((2, 0, 1), 'x'), ((1, 2, 0), 'y'), ((1, 0, 2), 'z sw'), ((2, 1, 0), 'x sw'), ((0, 2, 1), 'y sw')):
        for sign in (1.0, -1.0):
            run(f"N={'+' if sign>0 else '-'}{nm} Q={Q}", pm, sign, Q)
