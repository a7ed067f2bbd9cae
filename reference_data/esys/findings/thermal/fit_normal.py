# Replays the normal force of a run of pairs.py from the previous step's printed positions and compares it bit for bit
# with the printed accelerations, for several floating-point forms of the stiffness.
# usage: python3 fit_normal.py RUNDIR [K]
import sys, math
from collections import defaultdict
d = sys.argv[1]; K = float(sys.argv[2]) if len(sys.argv) > 2 else 50.0
S = defaultdict(dict)
for line in open(d + "/state.txt"):
    f = line.split()
    t, i = int(f[0]), int(f[1])
    S[t][i] = dict(x=[float(v) for v in f[3:6]], v=[float(v) for v in f[7:10]], w=[float(v) for v in f[11:14]],
                   a=[float(v) for v in f[15:18]], aa=[float(v) for v in f[19:22]], m=float(f[23]), r=float(f[25]))
forms = {
    "K*mn*mn/(0.5*r0)": lambda r1, r2: K * (min(r1, r2) * min(r1, r2)) / (0.5 * (r1 + r2)),
    "K*(mn*mn)/((r1+r2)*0.5)": lambda r1, r2: K * (min(r1, r2) * min(r1, r2)) / ((r1 + r2) * 0.5),
    "K*mn*mn/r0*2": lambda r1, r2: K * (min(r1, r2) * min(r1, r2)) / (r1 + r2) * 2.0,
    "2*K*mn*mn/r0": lambda r1, r2: 2.0 * K * min(r1, r2) * min(r1, r2) / (r1 + r2),
    "K*(2*mn*mn/r0)": lambda r1, r2: K * (2.0 * min(r1, r2) * min(r1, r2) / (r1 + r2)),
    "K*(mn*mn*2/r0)": lambda r1, r2: K * (min(r1, r2) * min(r1, r2) * 2.0 / (r1 + r2)),
    "K*mn*mn*2/r0": lambda r1, r2: K * min(r1, r2) * min(r1, r2) * 2.0 / (r1 + r2),
    "K*(mn*mn/(0.5*r0))": lambda r1, r2: K * ((min(r1, r2) * min(r1, r2)) / (0.5 * (r1 + r2))),
    "K*mn*(mn/(0.5*r0))": lambda r1, r2: K * min(r1, r2) * (min(r1, r2) / (0.5 * (r1 + r2))),
    "K*(mn/(0.5*r0))*mn": lambda r1, r2: K * (min(r1, r2) / (0.5 * (r1 + r2))) * min(r1, r2),
}
pairs = [(0, 1), (2, 3), (4, 5), (6, 7)]
for name, kf in forms.items():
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
                dist = math.sqrt(dist2)
                k = kf(p["r"], q["r"])
                s = k * (dist - r0) / dist
                F = [D[c] * s for c in range(3)]
                for c in range(3):
                    acc[j][c] += F[c]; acc[i][c] -= F[c]
        for i in cur:
            for c in range(3):
                pred = acc[i][c] * (1.0 / cur[i]["m"])
                meas = cur[i]["a"][c]
                n += 1
                if pred == meas: ok += 1
                elif meas != 0: mx = max(mx, abs(pred - meas) / abs(meas))
                else: mx = max(mx, abs(pred))
    print("%-28s exact %d/%d  max rel %.3g" % (name, ok, n, mx))
