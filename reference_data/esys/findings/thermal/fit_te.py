# Scans more floating-point forms for the RotThermalElastic normal force (which is not bit-exact with the TF form).
# usage: python3 fit_te.py RUNDIR [K]
import sys, math, itertools
from collections import defaultdict
d = sys.argv[1]; K = float(sys.argv[2]) if len(sys.argv) > 2 else 50.0
S = defaultdict(dict)
for line in open(d + "/state.txt"):
    f = line.split()
    t, i = int(f[0]), int(f[1])
    S[t][i] = dict(x=[float(v) for v in f[3:6]], a=[float(v) for v in f[15:18]], m=float(f[23]), r=float(f[25]))
def mn(a, b): return min(a, b)
kforms = {
    "K*(m*m/(0.5*r0))": lambda r1, r2: K * ((mn(r1, r2) * mn(r1, r2)) / (0.5 * (r1 + r2))),
    "K*m*m/(0.5*r0)": lambda r1, r2: K * mn(r1, r2) * mn(r1, r2) / (0.5 * (r1 + r2)),
    "K*m*m/r0*2": lambda r1, r2: K * mn(r1, r2) * mn(r1, r2) / (r1 + r2) * 2,
    "K*(m*m)*2/r0": lambda r1, r2: K * (mn(r1, r2) * mn(r1, r2)) * 2 / (r1 + r2),
    "(K*m*m)/(0.5*r0)": lambda r1, r2: (K * mn(r1, r2) * mn(r1, r2)) / (0.5 * (r1 + r2)),
    "K*(m*m/(r1+r2))*2": lambda r1, r2: K * ((mn(r1, r2) * mn(r1, r2)) / (r1 + r2)) * 2,
    "K*m*(m/(0.5*r0))": lambda r1, r2: K * mn(r1, r2) * (mn(r1, r2) / (0.5 * (r1 + r2))),
    "K/(0.5*r0)*m*m": lambda r1, r2: K / (0.5 * (r1 + r2)) * mn(r1, r2) * mn(r1, r2),
}
# overlap-first forms: F = n * (k*delta) with n = D/dist etc.; sign conventions
fforms = {
    "D*(k*(dist-r0)/dist)": lambda D, dist, r0, k: [c * (k * (dist - r0) / dist) for c in D],
    "(D/dist)*(k*(dist-r0))": lambda D, dist, r0, k: [(c / dist) * (k * (dist - r0)) for c in D],
    "(D/dist)*(-k*(r0-dist))": lambda D, dist, r0, k: [(c / dist) * (-(k * (r0 - dist))) for c in D],
    "D*(1/dist)*(k*(dist-r0))": lambda D, dist, r0, k: [(c * (1.0 / dist)) * (k * (dist - r0)) for c in D],
    "k*(dist-r0)*(D/dist)": lambda D, dist, r0, k: [(k * (dist - r0)) * (c / dist) for c in D],
    "D*((dist-r0)/dist)*k": lambda D, dist, r0, k: [(c * ((dist - r0) / dist)) * k for c in D],
    "D*(k*((dist-r0)/dist))": lambda D, dist, r0, k: [c * (k * ((dist - r0) / dist)) for c in D],
    "D*k*(dist-r0)/dist": lambda D, dist, r0, k: [c * k * (dist - r0) / dist for c in D],
    "(D*k)*((dist-r0)/dist)": lambda D, dist, r0, k: [(c * k) * ((dist - r0) / dist) for c in D],
    "D*((dist-r0)*k/dist)": lambda D, dist, r0, k: [c * ((dist - r0) * k / dist) for c in D],
    "(D/dist)*(dist-r0)*k": lambda D, dist, r0, k: [(c / dist) * (dist - r0) * k for c in D],
    "(D/dist)*((dist-r0)*k)": lambda D, dist, r0, k: [(c / dist) * ((dist - r0) * k) for c in D],
}
pairs = [(0, 1), (2, 3), (4, 5), (6, 7)]
res = []
for (kn, kf), (fn, ff) in itertools.product(kforms.items(), fforms.items()):
    n = ok = 0; mx = 0.0
    for t in sorted(S):
        if t - 1 not in S: continue
        prev = S[t - 1]; cur = S[t]
        acc = {i: [0.0, 0.0, 0.0] for i in cur}
        for (i, j) in pairs:
            p, q = prev[i], prev[j]
            D = [p["x"][c] - q["x"][c] for c in range(3)]
            dist2 = D[0] * D[0] + D[1] * D[1] + D[2] * D[2]
            r0 = p["r"] + q["r"]
            if dist2 < r0 * r0:
                F = ff(D, math.sqrt(dist2), r0, kf(p["r"], q["r"]))
                for c in range(3):
                    acc[j][c] += F[c]; acc[i][c] -= F[c]
        for i in cur:
            for c in range(3):
                pred = acc[i][c] * (1.0 / cur[i]["m"]); meas = cur[i]["a"][c]; n += 1
                if pred == meas: ok += 1
                else: mx = max(mx, abs(pred - meas) / abs(meas) if meas else abs(pred))
    res.append((ok, n, mx, kn, fn))
for r in sorted(res, reverse=True)[:12]:
    print("exact %d/%d max rel %.3g  k=%s  F=%s" % r)
