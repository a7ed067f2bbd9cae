# variants of the final r (and of the normalisation of N) on the vector file's general-N successes
import collections
from cand import fillinwp
L = [l.split() for l in open('/work/main/reference_data/esys/findings/fillin/fillinwp3d_vectors.txt') if not l.startswith('#')]
for ro in ('R', 'local', 'global', 'local2', 'local3'):
    for no in ('div', 'inv'):
        k = collections.Counter()
        for t in L:
            v = [float.fromhex(x) for x in t[1:]]
            ps = [v[0:3], v[3:6], v[6:9]]; Q = v[9:12]; N = v[12:15]; rs = v[15:18]; lok = int(v[18]); lc = v[19:22]; lr = v[22]
            if not lok: continue
            o = fillinwp(ps, rs, Q, N, {'r': ro, 'n': no})
            if not o: continue
            k[t[0]+'_both'] += 1; k[t[0]+'_c'] += all(o[0][i] == lc[i] for i in range(3)); k[t[0]+'_r'] += o[1] == lr
        print(ro, no, dict(k))
