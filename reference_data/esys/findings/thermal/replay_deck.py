# Simulates esys_scripts/reference/thermal.py from its initial state with the measured laws (no heat, normal spring only,
# Euler integrator) and compares with ESyS's state.txt (every 10 steps) bit for bit.
# usage: python3 replay_deck.py REFDIR LAW     (LAW: RotThermalFriction | RotThermalElastic)
import sys, math
ref, law = sys.argv[1], sys.argv[2]
rho = 2650.0; dt = 2.0e-6; K = 1.0e5
parts = [(0, (-2.3e-3, 0.0, 0.0), 1.0e-3), (1, (-0.72e-3, 0.25e-3, 0.05e-3), 0.6e-3), (2, (0.62e-3, -0.1e-3, 0.0), 0.8e-3),
         (3, (1.9e-3, 0.35e-3, -0.1e-3), 0.5e-3), (4, (0.3e-3, 1.45e-3, 0.2e-3), 0.7e-3), (5, (-1.0e-3, -4.0e-3, 0.0), 0.9e-3),
         (6, (0.75e-3, -3.7e-3, 0.3e-3), 0.85e-3)]
vel = {0: (0.06, 0.0, 0.0), 1: (0.02, -0.01, 0.0), 2: (-0.01, 0.005, 0.002), 3: (-0.05, -0.01, 0.0), 4: (0.0, -0.04, 0.0),
       5: (0.04, 0.01, 0.0), 6: (-0.03, -0.005, 0.0)}
x = {i: list(p) for i, p, r in parts}; R = {i: r for i, p, r in parts}
m = {i: rho * 4.0 / 3.0 * math.pi * r * r * r for i, p, r in parts}
v = {i: list(vel[i]) for i in x}
ids = sorted(x)
ref_state = {}
for line in open(ref + "/state.txt"):
    f = line.split(); ref_state[(int(f[0]), int(f[1]))] = [float(s) for s in f[3:6] + f[7:10] + f[15:18]]
n = ok = 0; mx = 0.0
for t in range(1, 601):
    F = {i: [0.0, 0.0, 0.0] for i in ids}
    for a in ids:
        for b in ids:
            if b <= a: continue
            D = [x[a][c] - x[b][c] for c in range(3)]
            d2 = D[0] * D[0] + D[1] * D[1] + D[2] * D[2]; r0 = R[a] + R[b]
            if d2 < r0 * r0:
                dist = math.sqrt(d2); mn = min(R[a], R[b]); k = K * (2.0 * mn * mn / r0)
                if law == "RotThermalFriction":
                    Fv = [c * (k * (dist - r0) / dist) for c in D]
                else:
                    Fv = [(c / dist) * k * (dist - r0) for c in D]
                for c in range(3):
                    F[b][c] += Fv[c]; F[a][c] -= Fv[c]
    for i in ids:
        acc = [F[i][c] * (1.0 / m[i]) for c in range(3)]
        for c in range(3):
            v[i][c] += acc[c] * dt
            x[i][c] += v[i][c] * dt
        if (t, i) in ref_state:
            mine = x[i] + v[i] + acc
            for a_, b_ in zip(mine, ref_state[(t, i)]):
                n += 1
                if a_ == b_: ok += 1
                else: mx = max(mx, abs(a_ - b_) / max(abs(b_), 1e-300))
print("%s: %d/%d values (x, v, F/m at every printed step) identical, max rel diff %.3g" % (law, ok, n, mx))
