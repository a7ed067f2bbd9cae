# Scans how |D| is computed (summation order, fma) together with force forms, for a given stiffness expression.
# usage: python3 fit_dist.py RUNDIR KEXPR     e.g. KEXPR "K*(m*m/(0.5*r0))" (m = min radius) or "0.5*r0*K"
import sys, math, itertools
from collections import defaultdict
from fractions import Fraction
def fma(a, b, c):  # exact fused multiply-add (python < 3.13 has no math.fma)
    return float(Fraction(a) * Fraction(b) + Fraction(c))
d = sys.argv[1]; kexpr = sys.argv[2]; K = 50.0
S = defaultdict(dict)
for line in open(d + "/state.txt"):
    f = line.split(); t, i = int(f[0]), int(f[1])
    S[t][i] = dict(x=[float(v) for v in f[3:6]], a=[float(v) for v in f[15:18]], m=float(f[23]), r=float(f[25]))
def kf(r1, r2):
    m = min(r1, r2); r0 = r1 + r2; M = max(r1, r2)
    return eval(kexpr)
dforms = {
    "(xx+yy)+zz": lambda D: math.sqrt(D[0] * D[0] + D[1] * D[1] + D[2] * D[2]),
    "xx+(yy+zz)": lambda D: math.sqrt(D[0] * D[0] + (D[1] * D[1] + D[2] * D[2])),
    "(xx+zz)+yy": lambda D: math.sqrt(D[0] * D[0] + D[2] * D[2] + D[1] * D[1]),
    "fma": lambda D: math.sqrt(fma(D[2], D[2], fma(D[1], D[1], D[0] * D[0]))),
    "fma2": lambda D: math.sqrt(fma(D[0], D[0], fma(D[1], D[1], D[2] * D[2]))),
    "hypot": lambda D: math.hypot(D[0], D[1], D[2]),
}
fforms = {
    "D*(k*(dist-r0)/dist)": lambda D, dist, r0, k: [c * (k * (dist - r0) / dist) for c in D],
    "(D/dist)*(k*(dist-r0))": lambda D, dist, r0, k: [(c / dist) * (k * (dist - r0)) for c in D],
    "(D/dist)*(dist-r0)*k": lambda D, dist, r0, k: [(c / dist) * (dist - r0) * k for c in D],
    "D*(1/dist)*(k*(dist-r0))": lambda D, dist, r0, k: [(c * (1.0 / dist)) * (k * (dist - r0)) for c in D],
    "D*(k*((dist-r0)/dist))": lambda D, dist, r0, k: [c * (k * ((dist - r0) / dist)) for c in D],
}
pairs = [(0, 1), (2, 3), (4, 5), (6, 7)]
res = []
for (dn, df), (fn, ff) in itertools.product(dforms.items(), fforms.items()):
    n = ok = 0; mx = 0.0
    for t in sorted(S):
        if t - 1 not in S: continue
        for (i, j) in pairs:
            p, q = S[t - 1][i], S[t - 1][j]
            D = [p["x"][c] - q["x"][c] for c in range(3)]
            r0 = p["r"] + q["r"]
            if D[0] * D[0] + D[1] * D[1] + D[2] * D[2] >= r0 * r0: continue
            F = ff(D, df(D), r0, kf(p["r"], q["r"]))
            for c in range(3):
                for (pid, sg) in ((i, -1), (j, 1)):
                    pred = sg * F[c] * (1.0 / S[t][pid]["m"]); meas = S[t][pid]["a"][c]; n += 1
                    if pred == meas: ok += 1
                    else: mx = max(mx, abs(pred / meas - 1))
    res.append((ok, n, mx, dn, fn))
for r in sorted(res, reverse=True)[:6]:
    print("exact %d/%d max rel %.3g  dist=%s  F=%s" % r)
