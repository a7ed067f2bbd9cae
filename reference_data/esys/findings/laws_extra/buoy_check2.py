# Brute-force search of floating-point forms of the partially-submerged volume (see buoy_check.py):
# d = signed height of the centre above the surface, h = r - d = submerged depth.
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
gn = math.sqrt(sum(c * c for c in g)); up = [-c / gn for c in g]
def full(r): return 4.0 * pi * r * r * r / 3.0
caps_h = {  # wet cap of depth h
  "pi*h*h*(3r-h)/3": lambda h, r: pi * h * h * (3.0 * r - h) / 3.0,
  "pi*h^2*(r-h/3)": lambda h, r: pi * h * h * (r - h / 3.0),
  "pi*h*h*r-pi*h*h*h/3": lambda h, r: pi * h * h * r - pi * h * h * h / 3.0,
  "pi*(r*h*h-h*h*h/3)": lambda h, r: pi * (r * h * h - h * h * h / 3.0),
  "pi/3*(3*r*h*h-h*h*h)": lambda h, r: pi / 3.0 * (3.0 * r * h * h - h * h * h),
  "pi*(3*r*h*h-h*h*h)/3": lambda h, r: pi * (3.0 * r * h * h - h * h * h) / 3.0,
  "h*h*pi*(3r-h)/3": lambda h, r: h * h * pi * (3.0 * r - h) / 3.0,
  "1/3*pi*h*h*(3r-h)": lambda h, r: 1.0 / 3.0 * pi * h * h * (3.0 * r - h),
  "pi*h*h*(3r-h)*(1/3)": lambda h, r: pi * h * h * (3.0 * r - h) * (1.0 / 3.0),
}
caps_d = {  # submerged volume as function of d (centre height above the surface)
  "pi*(r-d)^2*(2r+d)/3": lambda d, r: pi * (r - d) * (r - d) * (2.0 * r + d) / 3.0,
  "pi/3*(r-d)^2*(2r+d)": lambda d, r: pi / 3.0 * (r - d) * (r - d) * (2.0 * r + d),
  "pi*(2r^3/3-r^2 d+d^3/3)": lambda d, r: pi * (2.0 * r * r * r / 3.0 - r * r * d + d * d * d / 3.0),
  "pi*(r^2(r-d)-(r^3-d^3)/3)": lambda d, r: pi * (r * r * (r - d) - (r * r * r - d * d * d) / 3.0),
  "full/2 - pi*(r*r*d - d*d*d/3)": lambda d, r: full(r) / 2.0 - pi * (r * r * d - d * d * d / 3.0),
  "full-dry cap": lambda d, r: full(r) - pi * (r + d) * (r + d) * (3.0 * r - (r + d)) / 3.0,
}
hs = {"d=x-H": lambda x: x[axis] - H, "d=x.up-H": lambda x: sum(x[c] * up[c] for c in range(3)) - H}
res = []
for (hn, hf) in hs.items():
    allc = [("h:" + k, (lambda f: lambda d, r: f(r - d, r))(f)) for k, f in caps_h.items()] + \
           [("h2:" + k, (lambda f: lambda d, r: f(r + (-d), r))(f)) for k, f in caps_h.items()] + \
           [("d:" + k, f) for k, f in caps_d.items()]
    for (cn, cf), branch in itertools.product(allc, ["none", "dry-if-below"]):
        nbad = 0; worst = 0.0; bad = []
        for t in ts:
            for i in range(len(offs)):
                x = st[(t - 1, i)]["x"]; r = R; d = hf(x)
                if d >= r: V = 0.0
                elif d <= -r: V = full(r)
                elif branch == "dry-if-below" and d < 0: V = full(r) - cf(-d, r)
                else: V = cf(d, r)
                for c in range(3):
                    e = ((-g[c] * rho) * V) * (1.0 / st[(t, i)]["m"]) + 0.0; a = st[(t, i)]["a"][c]
                    if e != a:
                        nbad += 1; bad.append((t, offs[i], c))
                        if a: worst = max(worst, abs(e - a) / abs(a))
        res.append((nbad, worst, hn, cn, branch, bad[:5]))
res.sort(key=lambda r: (r[0], r[1]))
for r in res[:10]:
    print(r)
