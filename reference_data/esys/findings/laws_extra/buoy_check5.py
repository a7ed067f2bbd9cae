# "below the surface" entries only: V = full - dry cap (volume level or force level), many forms.
import sys, math, itertools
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
ts = sorted({t for t, _ in st if t > 0})
capf = {
  "pi*h*h*(3r-h)/3": lambda h, r: pi * h * h * (3.0 * r - h) / 3.0,
  "pi/3*h*h*(3r-h)": lambda h, r: pi / 3.0 * h * h * (3.0 * r - h),
  "pi*h*h*(r-h/3)": lambda h, r: pi * h * h * (r - h / 3.0),
  "pi*(h*h)*(3r-h)/3": lambda h, r: pi * (h * h) * (3.0 * r - h) / 3.0,
  "(pi*h*h/3)*(3r-h)": lambda h, r: (pi * h * h / 3.0) * (3.0 * r - h),
  "h*h*pi*(3r-h)/3": lambda h, r: h * h * pi * (3.0 * r - h) / 3.0,
}
fulls = {"4*pi*r^3/3": lambda r: 4.0 * pi * r * r * r / 3.0, "4/3*pi*r^3": lambda r: 4.0 / 3.0 * pi * r * r * r,
         "(4/3)*pi*(r*r*r)": lambda r: (4.0 / 3.0) * pi * (r * r * r), "4*pi*(r*r*r)/3": lambda r: 4.0 * pi * (r * r * r) / 3.0,
         "pi*r*r*r*4/3": lambda r: pi * r * r * r * 4.0 / 3.0, "4*pi/3*r^3": lambda r: 4.0 * pi / 3.0 * r * r * r}
hds = {"hd=r-(H-x)": lambda x, r: r - (H - x), "hd=r+(x-H)": lambda x, r: r + (x - H), "hd=(x-H)+r": lambda x, r: (x - H) + r,
       "hd=x+r-H": lambda x, r: x + r - H, "hd=(x+r)-H": lambda x, r: (x + r) - H}
F = lambda V, c: (-g[c] * rho) * V
cands = {}
for (cn, cf), (fn, ff), (hn, hf) in itertools.product(capf.items(), fulls.items(), hds.items()):
    cands["V:" + fn + "-" + cn + "," + hn] = (lambda cf, ff, hf: lambda x, r, c: F(ff(r) - cf(hf(x, r), r), c))(cf, ff, hf)
    cands["F:" + fn + "-" + cn + "," + hn] = (lambda cf, ff, hf: lambda x, r, c: F(ff(r), c) - F(cf(hf(x, r), r), c))(cf, ff, hf)
    cands["F2:" + fn + "-" + cn + "," + hn] = (lambda cf, ff, hf: lambda x, r, c: (-g[c]) * (rho * ff(r) - rho * cf(hf(x, r), r)))(cf, ff, hf)
ok = None; n = 0
for t in ts:
    for i in range(len(offs)):
        x = st[(t - 1, i)]["x"][axis]; r = R; m = st[(t, i)]["m"]; d = x - H
        if not (-r < d < 0): continue
        n += 1
        c = {k for k, f in cands.items() if all((f(x, r, cc) * (1.0 / m) + 0.0) == st[(t, i)]["a"][cc] for cc in range(3))}
        ok = c if ok is None else ok & c
print(n, "entries;", len(ok), "forms match all:"); [print("  ", k) for k in sorted(ok)[:30]]
