# general N: the centre matches; which formula gives r?
import collections, math
import cand
from cand import n2, dot
L = [l.split() for l in open('/work/main/reference_data/esys/findings/fillin/fillinwp3d_vectors.txt') if not l.startswith('#')]
cnt = collections.Counter(); tot = 0
for t in L:
    v = [float.fromhex(x) for x in t[1:]]
    ps = [v[0:3], v[3:6], v[6:9]]; Q = v[9:12]; N = v[12:15]; rs = v[15:18]; lok = int(v[18]); lc = v[19:22]; lr = v[22]
    if not lok or t[0] != 'G': continue
    o = cand.fillinwp(ps, rs, Q, N)
    if not o or any(o[0][i] != lc[i] for i in range(3)): continue
    tot += 1
    L_ = math.sqrt(n2(N)); n = [x / L_ for x in N]
    P1 = [ps[0][i] - Q[i] for i in range(3)]
    if dot(n, P1) < 0: n = [-x for x in n]
    M = lc
    ML = [M[i] - Q[i] for i in range(3)]
    C = {}
    C['n.(M-Q)'] = dot(n, ML)
    C['n.M - n.Q'] = dot(n, M) - dot(n, Q)
    C['|N|-scaled'] = dot(N, ML) / L_
    C['|N|-scaled abs'] = abs(dot(N, ML)) / L_
    C['dist p1'] = math.sqrt(n2([M[i] - ps[0][i] for i in range(3)])) - rs[0]
    C['dist p3'] = math.sqrt(n2([M[i] - ps[2][i] for i in range(3)])) - rs[2]
    C['dist p2'] = math.sqrt(n2([M[i] - ps[1][i] for i in range(3)])) - rs[1]
    for k, x in C.items(): cnt[k] += abs(x) == lr
print(tot, cnt)
