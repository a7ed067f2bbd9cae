# Is the normal force exactly u*M for one double M, with u = fl(D/dist) (or fl(D*(1/dist)))? Reports, per form of u,
# how many contact-steps are consistent, and for those the offset (ulp) of M from candidate magnitudes.
# usage: python3 te_unit.py RUNDIR KEXPR
import sys, math
from fractions import Fraction as Fr
from collections import defaultdict
d = sys.argv[1]; kexpr = sys.argv[2]; K = 50.0
S = defaultdict(dict)
for line in open(d + "/state.txt"):
    f = line.split(); t, i = int(f[0]), int(f[1])
    S[t][i] = dict(x=[float(v) for v in f[3:6]], a=[float(v) for v in f[15:18]], m=float(f[23]), r=float(f[25]))
def kf(r1, r2):
    m = min(r1, r2); r0 = r1 + r2
    return eval(kexpr)
pairs = [(0, 1), (2, 3), (4, 5), (6, 7)]
for uname in ["D/dist", "D*(1/dist)"]:
    cons = empty = 0; offs = defaultdict(lambda: defaultdict(int))
    for t in sorted(S):
        if t - 1 not in S: continue
        for (i, j) in pairs:
            p, q = S[t - 1][i], S[t - 1][j]
            if S[t][j]["m"] != 1.0: continue
            D = [p["x"][c] - q["x"][c] for c in range(3)]
            r0 = p["r"] + q["r"]
            dist2 = D[0] * D[0] + D[1] * D[1] + D[2] * D[2]
            if dist2 >= r0 * r0: continue
            dist = math.sqrt(dist2)
            u = [c / dist for c in D] if uname == "D/dist" else [c * (1.0 / dist) for c in D]
            lo, hi = Fr(-10**9), Fr(10**9)
            for c in range(3):
                F = S[t][j]["a"][c]
                a, b = (Fr(F) - Fr(math.ulp(F)) / 2) / Fr(u[c]), (Fr(F) + Fr(math.ulp(F)) / 2) / Fr(u[c])
                if a > b: a, b = b, a
                lo, hi = max(lo, a), min(hi, b)
            if lo > hi: empty += 1; continue
            cons += 1
            k = kf(p["r"], q["r"])
            M = float((lo + hi) / 2)
            for mn, mv in [("k*(dist-r0)", k * (dist - r0)), ("(dist-r0)*k", (dist - r0) * k), ("-(k*(r0-dist))", -(k * (r0 - dist)))]:
                offs[mn][round((M - mv) / math.ulp(mv))] += 1
    print(uname, "consistent", cons, "empty", empty, {a: dict(b) for a, b in offs.items()})
