# Is the normal force of a run exactly D*s for one double s per contact and step? Prints the s interval consistent with
# all three printed components and where the TF-form s lies in it. usage: python3 te_scalar.py RUNDIR KEXPR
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
def ulp(x): return math.ulp(x)
pairs = [(0, 1), (2, 3), (4, 5), (6, 7)]
empty = inside = outside = 0; offs = defaultdict(int)
for t in sorted(S):
    if t - 1 not in S or t > 60: continue
    for (i, j) in pairs:
        p, q = S[t - 1][i], S[t - 1][j]
        if S[t][j]["m"] != 1.0: continue  # only unit-mass p2 so a == F exactly
        D = [p["x"][c] - q["x"][c] for c in range(3)]
        r0 = p["r"] + q["r"]
        dist = math.sqrt(D[0] * D[0] + D[1] * D[1] + D[2] * D[2])
        s_pred = kf(p["r"], q["r"]) * (dist - r0) / dist
        lo, hi = Fr(-10**9), Fr(10**9)
        for c in range(3):
            F = S[t][j]["a"][c]
            a, b = (Fr(F) - Fr(ulp(F)) / 2) / Fr(D[c]), (Fr(F) + Fr(ulp(F)) / 2) / Fr(D[c])
            if a > b: a, b = b, a
            lo, hi = max(lo, a), min(hi, b)
        if lo > hi: empty += 1; continue
        # candidate doubles in [lo,hi]
        x = float(lo); cands = []
        while Fr(x) <= hi:
            if Fr(x) >= lo: cands.append(x)
            x = math.nextafter(x, math.inf)
        if s_pred in cands: inside += 1
        else:
            outside += 1
            if cands:
                u = round((cands[0] - s_pred) / ulp(s_pred)); offs[u] += 1
print("empty", empty, "s_pred consistent", inside, "not", outside, "ulp offsets of first candidate", dict(offs))
