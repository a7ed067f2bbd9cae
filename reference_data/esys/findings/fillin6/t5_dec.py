# decision mismatches between cand.py and the library on the vector file: features
import collections, math
from cand import fillinwp, n2, dot
L = [l.split() for l in open('/work/main/reference_data/esys/findings/fillin/fillinwp3d_vectors.txt') if not l.startswith('#')]
rows = []
for t in L:
    v = [float.fromhex(x) for x in t[1:]]
    ps = [v[0:3], v[3:6], v[6:9]]; Q = v[9:12]; N = v[12:15]; rs = v[15:18]; lok = int(v[18]); lc = v[19:22]; lr = v[22]
    o = fillinwp(ps, rs, Q, N, {'r': 'local'})
    Ln = math.sqrt(n2(N)); n = [x / Ln for x in N]
    h = [dot(n, [p[i] - Q[i] for i in range(3)]) for p in ps]
    side = ''.join('+' if x > 0 else '-' for x in h)
    cut = ''.join('c' if abs(x) < r else '.' for x, r in zip(h, rs))
    rows.append((t[0], lok, o is not None, side, cut, o, h))
c = collections.Counter((k, lok, ok, side if side[0] == '+' else ''.join('+' if s == '-' else '-' for s in side), cut) for k, lok, ok, side, cut, o, h in rows)
for key in sorted(c): print(key, c[key])
