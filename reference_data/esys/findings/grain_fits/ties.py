"""Which of the two tangent spheres ESyS keeps when both have one radius (the centre matrix
singular: two equal spheres differing only along the wall normal, in 3D; a pair differing only
along the normal in 2D), against the generic case (two radii: the smaller one). Prints, per
case kind, the sign pattern of kept - other centre (grain_fits.md §3)."""
import collections, random
import numpy as np
from common import oracle, fits

random.seed(3)


def run3(axis, zs, label):
    n = [0.0] * 3; n[axis] = 1.0; cnt = collections.Counter()
    for _ in range(300):
        ps = [[random.uniform(0.2, 1.2) for _ in range(3)] for _ in range(3)]
        rs = [random.uniform(0.1, 0.3) for _ in range(3)]
        for p, r in zip(ps, rs):
            p[axis] = max(p[axis], r + 0.01)
        for j, c in zs:
            ps[j][c] = ps[0][c]
        if zs:
            rs[1] = rs[0]
        ok, c, _ = oracle.fillinwp3(ps[0], ps[1], ps[2], [0, 0, 0], n, *rs)
        S = [s for s in fits(ps, rs, [0, 0, 0], n) if s[1] > 0]
        if not ok or len(S) < 2:
            cnt['esys fails' if not ok else 'one fit'] += 1; continue
        pick = int(np.argmin([np.abs(s[0] - c).max() for s in S]))
        dr = S[pick][1] - S[1 - pick][1]
        sg = tuple('-' if x < -1e-9 else '+' if x > 1e-9 else '0' for x in S[pick][0] - S[1 - pick][0])
        cnt[('r smaller' if dr < -1e-9 else 'r larger' if dr > 1e-9 else 'r equal', sg)] += 1
    print("3D normal %s, %s:" % ("xyz"[axis], label), dict(cnt))


def run2(axis, zc, label):
    n = [0.0] * 2; n[axis] = 1.0; line = [n[1], n[0], 0.0]; cnt = collections.Counter()
    for _ in range(300):
        ps = [[random.uniform(0.2, 1.2) for _ in range(2)] for _ in range(2)]
        rs = [random.uniform(0.1, 0.3) for _ in range(2)]
        for p, r in zip(ps, rs):
            p[axis] = max(p[axis], r + 0.01)
        ps[1][zc] = ps[0][zc]; rs[1] = rs[0]
        ok, c, _ = oracle.fillinwp2(ps[0] + [0.0], ps[1] + [0.0], [0, 0, 0], line, *rs)
        S = [s for s in fits(ps, rs, [0, 0], n) if s[1] > 0]
        if not ok or len(S) < 2:
            cnt['esys fails' if not ok else 'one fit'] += 1; continue
        pick = int(np.argmin([np.abs(s[0] - np.array(c[:2])).max() for s in S]))
        cnt[tuple('-' if x < -1e-9 else '+' if x > 1e-9 else '0' for x in S[pick][0] - S[1 - pick][0])] += 1
    print("2D normal %s, %s:" % ("xy"[axis], label), dict(cnt))


run3(0, [(1, 1), (1, 2)], 'pair along x, equal radii')
run3(1, [(1, 0), (1, 2)], 'pair along y, equal radii')
run3(2, [(1, 0), (1, 1)], 'pair along z, equal radii')
run3(0, [], 'generic')
run2(0, 1, 'pair along x, equal radii')
run2(1, 0, 'pair along y, equal radii')
