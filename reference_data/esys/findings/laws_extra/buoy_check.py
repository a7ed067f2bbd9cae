# Replays buoy_probe.py's state.txt: the buoyancy force of step t is recomputed from the positions of step
# t-1 (step 0 = the deck's initial positions) with candidate formulas and compared bit for bit with
# ESyS's getLinearAcceleration (= F*(1/m)).   usage: buoy_check.py state.txt AX AY AZ RHO H AXIS
import sys, math, itertools
ax, ay, az, rho, H = [float(v) for v in sys.argv[2:7]]; axis = int(sys.argv[7]); g = [ax, ay, az]
R = 1.0e-3
offs = [-3.0, -1.0, -0.999, -0.75, -0.5, -0.25, 0.0, 0.25, 0.5, 0.75, 0.999, 1.0, 1.001, 3.0]
st = {}
for line in open(sys.argv[1]):
    w = line.split()
    st[(int(w[0]), int(w[1]))] = dict(x=[float(c) for c in w[3:6]], a=[float(c) for c in w[15:18]], m=float(w[23]), r=float(w[25]))
for i, s in enumerate(offs):
    p = [0.0, 0.0, 0.0]; p[axis] = H + s * R; p[(axis + 1) % 3] = (i - 7) * 3.0e-3
    st[(0, i)] = dict(x=p)
ts = sorted({t for t, _ in st if t > 0}); ids = range(len(offs))
gn = math.sqrt(sum(c * c for c in g)); up = [-c / gn for c in g]
heights = {
  "h=H-(x.up-r) (x.up=dot)": lambda x, r: H - (sum(x[c] * up[c] for c in range(3)) - r),
  "h=(H-x_axis)+r": lambda x, r: (H - x[axis]) + r,
  "h=H-x_axis+r": lambda x, r: H - x[axis] + r,
  "h=r-(x_axis-H)": lambda x, r: r - (x[axis] - H),
  "h=(H+r)-x_axis": lambda x, r: (H + r) - x[axis],
}
vols = {
  "pi*h*h*(3r-h)/3": lambda h, r: math.pi * h * h * (3.0 * r - h) / 3.0,
  "pi/3*h^2*(3r-h)": lambda h, r: (math.pi / 3.0) * h * h * (3.0 * r - h),
  "pi*h^2*(r-h/3)": lambda h, r: math.pi * h * h * (r - h / 3.0),
  "(pi*h*h/3)*(3r-h)": lambda h, r: (math.pi * h * h / 3.0) * (3.0 * r - h),
  "pi*(h*h)*(3r-h)/3": lambda h, r: math.pi * (h * h) * (3.0 * r - h) / 3.0,
  "4/3pi r^3 - pi d^2(3r-d)/3": lambda h, r: 4.0 / 3.0 * math.pi * r ** 3 - math.pi * (2 * r - h) ** 2 * (3.0 * r - (2 * r - h)) / 3.0,
}
fulls = {"4/3*pi*r^3": lambda r: 4.0 / 3.0 * math.pi * r * r * r, "4*pi*r^3/3": lambda r: 4.0 * math.pi * r * r * r / 3.0,
         "(4/3)*pi*r**3": lambda r: (4.0 / 3.0) * math.pi * r ** 3, "4/3*pi*(r*r*r)": lambda r: 4.0 / 3.0 * math.pi * (r * r * r)}
forces = {"-(rho*V)*g": lambda V, c: -(rho * V) * g[c], "-rho*V*g": lambda V, c: -rho * V * g[c], "g*(-rho*V)": lambda V, c: g[c] * (-rho * V),
          "-(g*(rho*V))": lambda V, c: -(g[c] * (rho * V)), "-g*rho*V": lambda V, c: (-g[c] * rho) * V}
res = []
for (hn, hf), (vn, vf), (fn, ff), (ffn, fff) in itertools.product(heights.items(), vols.items(), fulls.items(), forces.items()):
    nex = nbad = 0; worst = 0.0; bad = []
    for t in ts:
        for i in ids:
            x = st[(t - 1, i)]["x"]; r = R; h = hf(x, r)
            if h <= 0: V = 0.0
            elif h >= 2 * r: V = ff(r)
            else: V = vf(h, r)
            for c in range(3):
                e = fff(V, c) * (1.0 / st[(t, i)]["m"]); a = st[(t, i)]["a"][c]
                e = e + 0.0
                if e == a: nex += 1
                else:
                    nbad += 1; bad.append((t, i, c))
                    if a: worst = max(worst, abs(e - a) / abs(a))
    res.append((nbad, worst, hn, vn, ffn, fn, bad[:4]))
res.sort(key=lambda r: (r[0], r[1]))
for r in res[:12]:
    print(r)
