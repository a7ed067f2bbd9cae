# Broad search for the FP form of a normal force (RotElastic-family): direction vectors built from the contact point,
# dist from them, magnitude forms. usage: python3 fit_dir.py RUNDIR KEXPR
import sys, math, itertools
from collections import defaultdict
d = sys.argv[1]; kexpr = sys.argv[2]; K = 50.0
S = defaultdict(dict)
for line in open(d + "/state.txt"):
    f = line.split(); t, i = int(f[0]), int(f[1])
    S[t][i] = dict(x=[float(v) for v in f[3:6]], a=[float(v) for v in f[15:18]], m=float(f[23]), r=float(f[25]))
def kf(r1, r2):
    m = min(r1, r2); r0 = r1 + r2
    return eval(kexpr)
def sub(a, b): return [a[c] - b[c] for c in range(3)]
def add(a, b): return [a[c] + b[c] for c in range(3)]
def mul(a, s): return [a[c] * s for c in range(3)]
def nrm(a): return math.sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2])
def dirs(x1, x2, r1, r2):
    D = sub(x1, x2); r0 = r1 + r2
    pos2 = add(x2, mul(D, r2 / r0))
    pos1 = sub(x1, mul(D, r1 / r0))
    out = {"D": D, "pos2-x2": sub(pos2, x2), "x1-pos2": sub(x1, pos2), "pos1-x2": sub(pos1, x2), "x1-pos1": sub(x1, pos1),
           "-(x2-x1)": [-(x2[c] - x1[c]) for c in range(3)]}
    return out
def mags(k, dist, r0):
    return {"k*(dist-r0)/dist": None, "k*(dist-r0)": k * (dist - r0), "(k*(dist-r0))/dist": (k * (dist - r0)) / dist}
pairs = [(0, 1), (2, 3), (4, 5), (6, 7)]
cnt = defaultdict(lambda: [0, 0])
for t in sorted(S):
    if t - 1 not in S: continue
    for (i, j) in pairs:
        p, q = S[t - 1][i], S[t - 1][j]
        D = sub(p["x"], q["x"]); r0 = p["r"] + q["r"]
        if D[0] * D[0] + D[1] * D[1] + D[2] * D[2] >= r0 * r0: continue
        k = kf(p["r"], q["r"]); dist = nrm(D)
        for dn, V in dirs(p["x"], q["x"], p["r"], q["r"]).items():
            dV = nrm(V)
            # direction-unit forms with distances: dist from D, or from V (then scaled)
            cands = {}
            cands["V*(k*(dist-r0)/dV)"] = mul(V, k * (dist - r0) / dV)
            cands["(V/dV)*(k*(dist-r0))"] = [(c / dV) * (k * (dist - r0)) for c in V]
            cands["(V*(1/dV))*(k*(dist-r0))"] = [(c * (1.0 / dV)) * (k * (dist - r0)) for c in V]
            cands["V*(k*(dist-r0)/dist)"] = mul(V, k * (dist - r0) / dist)
            cands["(V/dist)*(k*(dist-r0))"] = [(c / dist) * (k * (dist - r0)) for c in V]
            cands["(V/dV)*k*(dist-r0)"] = [(c / dV) * k * (dist - r0) for c in V]
            cands["V*((dist-r0)/dist)*k"] = [c * ((dist - r0) / dist) * k for c in V]
            cands["(V*k)*((dist-r0)/dist)"] = [(c * k) * ((dist - r0) / dist) for c in V]
            cands["V*k*(dist-r0)/dist"] = [c * k * (dist - r0) / dist for c in V]
            cands["V*k*(1-r0/dist)"] = [c * k * (1 - r0 / dist) for c in V]
            cands["V*(k*(1-r0/dist))"] = [c * (k * (1 - r0 / dist)) for c in V]
            cands["V*k - (V/dist)*(k*r0)"] = [c * k - (c / dist) * (k * r0) for c in V]
            cands["k*(V - (V/dist)*r0)"] = [k * (c - (c / dist) * r0) for c in V]
            cands["(V - (V/dist)*r0)*k"] = [(c - (c / dist) * r0) * k for c in V]
            cands["k*(V - V*(r0/dist))"] = [k * (c - c * (r0 / dist)) for c in V]
            for cn, F in cands.items():
                key = dn + " " + cn
                for c in range(3):
                    for (pid, sg) in ((i, -1), (j, 1)):
                        cnt[key][1] += 1
                        cnt[key][0] += (sg * F[c] * (1.0 / S[t][pid]["m"]) == S[t][pid]["a"][c])
for key, (ok, n) in sorted(cnt.items(), key=lambda kv: -kv[1][0])[:8]:
    print("%d/%d %s" % (ok, n, key))
