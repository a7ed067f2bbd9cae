# Like fit_normal.py but scans force forms (with the stiffness forms that can be exact) for one run dir.
# usage: python3 fit_normal2.py RUNDIR [K]
import sys, math, itertools
from collections import defaultdict
d = sys.argv[1]; K = float(sys.argv[2]) if len(sys.argv) > 2 else 50.0
S = defaultdict(dict)
for line in open(d + "/state.txt"):
    f = line.split()
    t, i = int(f[0]), int(f[1])
    S[t][i] = dict(x=[float(v) for v in f[3:6]], a=[float(v) for v in f[15:18]], m=float(f[23]), r=float(f[25]))
kforms = {
    "K*(mn*mn/(0.5*r0))": lambda r1, r2: K * ((min(r1, r2) * min(r1, r2)) / (0.5 * (r1 + r2))),
    "K*(2*mn*mn/r0)": lambda r1, r2: K * (2.0 * min(r1, r2) * min(r1, r2) / (r1 + r2)),
    "K*mn*mn/(0.5*r0)": lambda r1, r2: K * (min(r1, r2) * min(r1, r2)) / (0.5 * (r1 + r2)),
}
def f1(D, dist, r0, k): s = k * (dist - r0) / dist; return [c * s for c in D]
def f2(D, dist, r0, k): s = k * (dist - r0); return [(c / dist) * s for c in D]
def f3(D, dist, r0, k): s = k * (dist - r0); return [c * (1.0 / dist) * s for c in D]
def f4(D, dist, r0, k): s = -k * (r0 - dist) / dist; return [c * s for c in D]
def f5(D, dist, r0, k): s = k * (r0 - dist); return [-(c / dist) * s for c in D]
def f6(D, dist, r0, k): s = (dist - r0) / dist; return [c * s * k for c in D]
def f7(D, dist, r0, k): s = k * (dist - r0); return [c * s / dist for c in D]
def f8(D, dist, r0, k): s = k * ((dist - r0) / dist); return [c * s for c in D]
def f9(D, dist, r0, k): inv = 1.0 / dist; s = k * (dist - r0); return [(c * inv) * s for c in D]
fforms = dict(f1=f1, f2=f2, f3=f3, f4=f4, f5=f5, f6=f6, f7=f7, f8=f8, f9=f9)
pairs = [(0, 1), (2, 3), (4, 5), (6, 7)]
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
    print("%-22s %s exact %d/%d  max rel %.3g" % (kn, fn, ok, n, mx))
