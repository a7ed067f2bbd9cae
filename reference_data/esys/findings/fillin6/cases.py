# build and cache oracle cases: N=+z, Q=0, spheres above; sets by input bits
import random, pickle, os, sys
from common import *
def get(name, bits, n=300, seed=0, Q=(0.0,0.0,0.0), N=(0.0,0.0,1.0), gen=None):
    fn = f'/tmp/f6/{name}.pkl'
    if os.path.exists(fn): return pickle.load(open(fn, 'rb'))
    rng = random.Random(seed); out = []
    while len(out) < n:
        ps, rs = (gen or case_z)(rng, bits=bits)
        ok, c, r = call(ps, rs, Q, N)
        if ok: out.append((ps, rs, c, r))
    pickle.dump(out, open(fn, 'wb')); return out
