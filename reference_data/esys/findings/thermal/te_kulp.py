# For each pair of a pairs.py run: which stiffness k (within +-6 ulp of K*(m*m/(0.5*r0))) and force form reproduce
# every printed acceleration of that pair exactly?  usage: python3 te_kulp.py RUNDIR [K]
import sys, math
from collections import defaultdict
d = sys.argv[1]; K = float(sys.argv[2]) if len(sys.argv) > 2 else 50.0
S = defaultdict(dict)
for line in open(d + "/state.txt"):
    f = line.split(); t, i = int(f[0]), int(f[1])
    S[t][i] = dict(x=[float(v) for v in f[3:6]], a=[float(v) for v in f[15:18]], m=float(f[23]), r=float(f[25]))
fforms = {
    "D*(k*(dist-r0)/dist)": lambda D, dist, r0, k: [c * (k * (dist - r0) / dist) for c in D],
    "(D/dist)*(k*(dist-r0))": lambda D, dist, r0, k: [(c / dist) * (k * (dist - r0)) for c in D],
    "(D/dist)*(dist-r0)*k": lambda D, dist, r0, k: [(c / dist) * (dist - r0) * k for c in D],
    "D*(1/dist)*(k*(dist-r0))": lambda D, dist, r0, k: [(c * (1.0 / dist)) * (k * (dist - r0)) for c in D],
    "D*(k*((dist-r0)/dist))": lambda D, dist, r0, k: [c * (k * ((dist - r0) / dist)) for c in D],
}
pairs = [(0, 1), (2, 3), (4, 5), (6, 7)]
for (i, j) in pairs:
    r1, r2 = S[1][i]["r"], S[1][j]["r"]; r0 = r1 + r2; m = min(r1, r2)
    k0 = K * (m * m / (0.5 * r0))
    for fn, ff in fforms.items():
        for u in range(-6, 7):
            k = k0
            for _ in range(abs(u)): k = math.nextafter(k, math.inf if u > 0 else -math.inf)
            n = ok = 0
            for t in sorted(S):
                if t - 1 not in S: continue
                p, q = S[t - 1][i], S[t - 1][j]
                D = [p["x"][c] - q["x"][c] for c in range(3)]
                dist = math.sqrt(D[0] * D[0] + D[1] * D[1] + D[2] * D[2])
                if dist >= r0: continue
                F = ff(D, dist, r0, k)
                for c in range(3):
                    for (pid, sg) in ((i, -1), (j, 1)):
                        n += 1; ok += (sg * F[c] * (1.0 / S[t][pid]["m"]) == S[t][pid]["a"][c])
            if ok == n: print("pair", i, j, "k0 %r" % k0, "ulp", u, fn, "all %d exact" % n)
    print("pair", i, j, "done")
