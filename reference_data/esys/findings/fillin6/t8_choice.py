# root choice: both roots with r > 0; min r (R0 + R1 z), min r (n . local centre), or the first root
import random, collections, math
from common import oracle
from cand import fillinwp
random.seed(9)
tot = collections.Counter()
for it in range(6000):
    gen = it % 2
    axis = random.randrange(3); sign = random.choice((1.0, -1.0))
    if gen:
        n = [random.gauss(0, 1) for _ in range(3)]
    else:
        n = [0.0]*3; n[axis] = sign
    ps = [[random.uniform(-1.5, 1.5) for _ in range(3)] for _ in range(3)]
    rs = [random.uniform(0.05, 0.6) for _ in range(3)]
    Q = [random.uniform(-0.5, 0.5) for _ in range(3)]
    ok, c, r = oracle.fillinwp3(ps[0], ps[1], ps[2], Q, n, *rs)
    outs = {ch: fillinwp(ps, rs, Q, n, {'choose': ch}) for ch in ('minR', 'minlocal', 'first')}
    if len(set(str(o) for o in outs.values())) == 1: 
        tot['same'] += 1; tot['same_bit'] += bool(ok and outs['minR'] and outs['minR'][1] == r and list(outs['minR'][0]) == list(c)); tot['same_ok'] += ok; tot['same_dec'] += ok == (outs['minR'] is not None)
        continue
    for ch, o in outs.items():
        tot[ch + '_n'] += 1
        tot[ch + '_bit'] += bool(ok and o and o[1] == r and list(o[0]) == list(c)) or (not ok and o is None)
print(dict(tot))
