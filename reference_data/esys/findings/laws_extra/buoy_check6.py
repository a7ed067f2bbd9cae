# Per-entry diagnosis: which ulp offsets of the wet-cap volume reproduce ESyS (with several h forms).
import sys, math
ax, ay, az, rho, H = [float(v) for v in sys.argv[2:7]]; axis = int(sys.argv[7]); g = [ax, ay, az]
R = 1.0e-3; pi = math.pi
offs = [-3.0, -1.0, -0.999, -0.75, -0.5, -0.25, 0.0, 0.25, 0.5, 0.75, 0.999, 1.0, 1.001, 3.0]
st = {}
for line in open(sys.argv[1]):
    w = line.split()
    st[(int(w[0]), int(w[1]))] = dict(x=[float(c) for c in w[3:6]], a=[float(c) for c in w[15:18]], m=float(w[23]))
for i, s in enumerate(offs):
    p = [0.0, 0.0, 0.0]; p[axis] = H + s * R; p[(axis + 1) % 3] = (i - 7) * 3.0e-3
    st[(0, i)] = dict(x=p)
ts = sorted({t for t, _ in st if t > 0}); c = axis
for t in ts:
    for i in range(len(offs)):
        x = st[(t - 1, i)]["x"][axis]; r = R; m = st[(t, i)]["m"]; d = x - H
        if not (-r < d < r): continue
        a = st[(t, i)]["a"][c]
        hs = {"H-(x-r)": H - (x - r), "r-(x-H)": r - (x - H), "(H-x)+r": (H - x) + r}
        out = []
        for hn, h in hs.items():
            V = pi * h * h * (3.0 * r - h) / 3.0
            okk = [k for k in range(-4, 5) if ((-g[c] * rho) * (V + k * math.ulp(V))) * (1.0 / m) == a]
            out.append("%s:%s" % (hn, okk))
        print(t, offs[i], repr(x), " ".join(out))
