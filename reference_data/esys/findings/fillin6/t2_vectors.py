# cand.py against fillin/fillinwp3d_vectors.txt (1200 cases, general N)
import collections
from cand import fillinwp
L = [l.split() for l in open('/work/main/reference_data/esys/findings/fillin/fillinwp3d_vectors.txt') if not l.startswith('#')]
st = collections.defaultdict(collections.Counter)
bad = []
for t in L:
    v = [float.fromhex(x) for x in t[1:]]
    ps = [v[0:3], v[3:6], v[6:9]]; Q = v[9:12]; N = v[12:15]; rs = v[15:18]; lok = int(v[18]); lc = v[19:22]; lr = v[22]
    try: o = fillinwp(ps, rs, Q, N)
    except ZeroDivisionError: o = None
    s = st[t[0]]; s['n'] += 1; s['lib_ok'] += lok; s['dec'] += (o is not None) == bool(lok)
    if lok and o:
        s['both'] += 1; s['r'] += o[1] == lr; e = o[1] == lr and all(o[0][i] == lc[i] for i in range(3)); s['all'] += e
        if not e: bad.append((t[0], o, lc, lr))
    elif lok != (o is not None): bad.append((t[0], 'dec', lok, o))
for k, s in st.items(): print(k, dict(s))
for b in bad[:10]: print(b)
