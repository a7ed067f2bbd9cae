# Where does the RotThermalElastic replay (TF form) miss? per particle id and step. usage: python3 te_pattern.py RUNDIR
import sys, math
from collections import defaultdict, Counter
d = sys.argv[1]; K = 50.0
S = defaultdict(dict)
for line in open(d + "/state.txt"):
    f = line.split(); t, i = int(f[0]), int(f[1])
    S[t][i] = dict(x=[float(v) for v in f[3:6]], a=[float(v) for v in f[15:18]], m=float(f[23]), r=float(f[25]))
pairs = [(0, 1), (2, 3), (4, 5), (6, 7)]
bad = Counter(); firstbad = {}
for t in sorted(S):
    if t - 1 not in S: continue
    prev = S[t - 1]; cur = S[t]
    for (i, j) in pairs:
        p, q = prev[i], prev[j]
        D = [p["x"][c] - q["x"][c] for c in range(3)]
        dist = math.sqrt(D[0] * D[0] + D[1] * D[1] + D[2] * D[2]); r0 = p["r"] + q["r"]
        m = min(p["r"], q["r"]); k = K * (m * m / (0.5 * r0))
        F = [c * (k * (dist - r0) / dist) for c in D]
        for c in range(3):
            for (pid, sg) in ((i, -1), (j, 1)):
                pred = sg * F[c] * (1.0 / cur[pid]["m"])
                if pred != cur[pid]["a"][c]:
                    bad[(pid, c)] += 1
                    firstbad.setdefault(pid, (t, c, pred, cur[pid]["a"][c], pred / cur[pid]["a"][c] - 1))
print(sorted(bad.items())); print(firstbad)
