# degenerate branch: library vs z = -qc/qb (and variants) and where the switch happens
import random, collections, math
from common import oracle
from lin_branch import parts, finish
from cand import fillinwp
random.seed(11)
rows = []
for it in range(3000):
    ps = [[random.uniform(-1, 1), random.uniform(-1, 1), 0] for _ in range(3)]
    rs = [random.uniform(0.1, 0.4) for _ in range(3)]
    K = 0.75
    for j in range(3): ps[j][2] = K - rs[j]
    eps = random.choice((0.0, 0.0, 10**random.uniform(-14, -5)))
    ps[1][2] += eps; ps[2][2] -= eps*random.uniform(-2, 2)
    if min(p[2] - r for p, r in zip(ps, rs)) <= 0: continue
    Q = [0.0, 0.0, 0.0]; N = [0, 0, 1.0]
    ok, c, r = oracle.fillinwp3(ps[0], ps[1], ps[2], Q, N, *rs)
    d = parts(ps, rs, Q, N)
    o = fillinwp(ps, rs, Q, N)
    reg = bool(ok and o and o[1] == r and list(o[0]) == list(c))
    cands = {}
    if d['qb'] != 0:
        cands['-qc/qb'] = finish(d, -d['qc']/d['qb'], Q)
        cands['-(qc/qb)'] = finish(d, -(d['qc']/d['qb']), Q)
        cands['qc/-qb'] = finish(d, d['qc']/(-d['qb']), Q)
        cands['-2qc/2qb'] = finish(d, (-2*d['qc'])/(2*d['qb']), Q)
    m = {k: (v[1] == r and list(v[0]) == list(c)) for k, v in cands.items()} if ok else {}
    rows.append((abs(d['qa']), ok, o is not None, reg, m, d))
rows.sort(key=lambda t: t[0])
cnt = collections.Counter()
for qa, ok, cok, reg, m, d in rows:
    b = 'qa=0' if qa == 0 else ('%.0e' % 10**math.floor(math.log10(qa)))
    cnt[(b, 'lib_ok' if ok else 'lib_fail', 'reg' if reg else '-', tuple(k for k, v in m.items() if v))] += 1
for k in sorted(cnt, key=lambda k: (float(k[0].replace('qa=0', '0')), k[1:])): print(k, cnt[k])
