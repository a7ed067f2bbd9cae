# checks vw_free.py's epot.dat (SUM of potential_energy, %.10e) against 0.5*|Fn|^2/k with k = K*(0.5*r0),
# Fn from the positions of the previous step (force computation of step t).
import sys, math
K = float(sys.argv[2]); st = {}
for line in open(sys.argv[1]):
    w = line.split(); st[(int(w[0]), int(w[1]))] = ([float(c) for c in w[3:6]], float(w[25]))
ep = [float(l) for l in open(sys.argv[3])]
ts = sorted({t for t, _ in st}); ids = sorted({i for _, i in st}); worst = 0.0; n = 0
for t in ts[1:]:
    E = 0.0
    for i in ids:
        for j in ids:
            if j <= i: continue
            (x1, ra), (x2, rb) = st[(t - 1, i)], st[(t - 1, j)]
            r0 = ra + rb; D = [x1[c] - x2[c] for c in range(3)]; d2 = sum(c * c for c in D)
            if d2 >= r0 * r0: continue
            dist = math.sqrt(d2); k = K * (0.5 * r0); f = [c * (k * (dist - r0) / dist) for c in D]
            E += 0.5 * sum(c * c for c in f) / k
    s = "%.10e" % E; n += 1
    if s != "%.10e" % ep[t - 1]:
        worst = max(worst, abs(E - ep[t - 1]) / max(abs(ep[t - 1]), 1e-300)); print("differ", t, s, ep[t - 1])
print("steps", n, "max rel diff of non-matching", worst)
