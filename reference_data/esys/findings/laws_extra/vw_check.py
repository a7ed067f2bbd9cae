# Replays vw_free.py's state.txt: force on each particle recomputed from the positions of the previous
# step with candidate VWFriction normal laws, compared with ESyS's getLinearAcceleration (= F/m).
import sys, math
K = float(sys.argv[2]); st = {}
for line in open(sys.argv[1]):
    w = line.split()
    t, i = int(w[0]), int(w[1])
    st[(t, i)] = dict(x=[float(c) for c in w[3:6]], a=[float(c) for c in w[15:18]], m=float(w[23]), r=float(w[25]))
ts = sorted({t for t, _ in st}); ids = sorted({i for _, i in st})
cands = {
  "k=K*(0.5*r0)": lambda r0: K * (0.5 * r0),
  "k=K*0.5*r0": lambda r0: K * 0.5 * r0,
  "k=K*r0/2": lambda r0: K * r0 / 2,
  "k=K*(0.5*r0)^2/r0*2": lambda r0: K * ((0.5 * r0) * (0.5 * r0)) / r0 * 2,
}
for name, kf in cands.items():
    nbad = nexact = 0; maxrel = 0.0
    for t in ts[1:]:
        F = {i: [0.0, 0.0, 0.0] for i in ids}
        for i in ids:
            for j in ids:
                if j <= i: continue
                x1, x2 = st[(t - 1, i)]["x"], st[(t - 1, j)]["x"]
                r0 = st[(t, i)]["r"] + st[(t, j)]["r"]
                D = [x1[c] - x2[c] for c in range(3)]
                d2 = D[0] * D[0] + D[1] * D[1] + D[2] * D[2]
                if d2 >= r0 * r0: continue
                dist = math.sqrt(d2); k = kf(r0)
                s = k * (dist - r0) / dist
                f = [D[c] * s for c in range(3)]
                for c in range(3):
                    F[j][c] += f[c]; F[i][c] -= f[c]
        for i in ids:
            m = st[(t, i)]["m"]
            for c in range(3):
                a = st[(t, i)]["a"][c]; e = F[i][c] / m
                if a == e: nexact += 1
                else:
                    nbad += 1
                    if a != 0: maxrel = max(maxrel, abs(e - a) / abs(a))
    print(name, "exact", nexact, "differ", nbad, "maxrel", maxrel)
