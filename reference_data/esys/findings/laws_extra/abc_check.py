# Replays abc_probe.py runs: recomputes the damping force of every step from the previous step's velocity
# with the LinDamping/RotDamping fixed-point iteration (reference velocity Vref) and compares with ESyS.
# usage: abc_check.py state.txt TYPE VISC MAXIT VREFX V0 [dt]
import sys, math
f, typ, nu, maxit, vrefx, v0 = sys.argv[1], sys.argv[2], float(sys.argv[3]), int(sys.argv[4]), float(sys.argv[5]), float(sys.argv[6])
dt = 1.0e-6; vref = [vrefx, 0.0, 0.0]
st = {}
for line in open(f):
    w = line.split(); t, i = int(w[0]), int(w[1])
    st[(t, i)] = dict(v=[float(c) for c in w[7:10]], w=[float(c) for c in w[11:14]], a=[float(c) for c in w[15:18]], aa=[float(c) for c in w[19:22]],
                      m=float(w[23]), r=float(w[25]))
ids = sorted({i for _, i in st}); ts = sorted({t for t, _ in st})
for i in ids: st[(0, i)] = dict(v=[v0, 0.5 * v0, 0.0], w=[0.0, 0.0, 100.0 * v0])
def damp(v, mass, variant):
    vr = [0.0, 0.0, 0.0]; it = 0
    while True:
        old = vr
        if variant == "A":
            vr = [(v[c] - vref[c]) + (dt / mass) * (0.0 - nu * mass * old[c]) for c in range(3)]
        else:
            vr = [v[c] - vref[c] + dt / mass * (0.0 - nu * mass * old[c]) for c in range(3)]
        it += 1
        d2 = sum((vr[c] - old[c]) ** 2 for c in range(3))
        if not (d2 * d2 > 1e-12) or it >= maxit: break
    if it >= maxit: return [0.0, 0.0, 0.0], it
    return [-nu * mass * vr[c] for c in range(3)], it
for variant in ["A", "B"]:
    nex = nbad = 0; worst = 0.0; its = set()
    for t in ts:
        if t == 0: continue
        for i in ids:
            if typ == "Damping":
                m = st[(t, i)]["m"]; F, it = damp(st[(t - 1, i)]["v"], m, variant); got = st[(t, i)]["a"]
                exp = [F[c] * (1.0 / m) for c in range(3)]
            else:
                r = st[(t, i)]["r"]; I = 0.4 * st[(t, i)]["m"] * r * r
                F, it = damp(st[(t - 1, i)]["w"], I, variant); got = st[(t, i)]["aa"]
                exp = [F[c] * (1.0 / I) for c in range(3)]
            its.add(it)
            for c in range(3):
                if exp[c] == got[c]: nex += 1
                else:
                    nbad += 1
                    if got[c]: worst = max(worst, abs(exp[c] - got[c]) / abs(got[c]))
    print("variant", variant, "exact", nex, "differ", nbad, "max rel", worst, "iterations seen", sorted(its))
