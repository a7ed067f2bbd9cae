# fraction-based forms of the submerged volume / force, all partially submerged entries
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
def vols(x, r):
    u = H - x; h = r + u
    Vf = {"4pi r3/3": 4.0 * pi * r * r * r / 3.0, "4/3 pi r3": 4.0 / 3.0 * pi * r * r * r, "(4/3)pi(r r r)": (4.0 / 3.0) * pi * (r * r * r), "4/3 pi pow": 4.0 / 3.0 * pi * math.pow(r, 3)}
    fr = {"h h (3r-h)/(4 r r r)": h * h * (3.0 * r - h) / (4.0 * r * r * r), "(h/r)^2(3-h/r)/4": (h / r) * (h / r) * (3.0 - h / r) / 4.0,
          "x=h/r; x*x*(3-x)/4": (lambda x: x * x * (3.0 - x) / 4.0)(h / r), "x=h/(2r); x*x*(3-2x)": (lambda x: x * x * (3.0 - 2.0 * x))(h / (2.0 * r)),
          "0.25*x*x*(3-x)": (lambda x: 0.25 * x * x * (3.0 - x))(h / r), "x=h/2r: 3x^2-2x^3": (lambda x: 3.0 * x * x - 2.0 * x * x * x)(h / (2.0 * r)),
          "(h*h*(3r-h))/(4*pow(r,3))": h * h * (3.0 * r - h) / (4.0 * math.pow(r, 3)),
          "x=u/r: (2+3x-x^3)/4": (lambda x: (2.0 + 3.0 * x - x * x * x) / 4.0)(u / r), "x=u/r: 0.5+0.75x-0.25x^3": (lambda x: 0.5 + 0.75 * x - 0.25 * x * x * x)(u / r),
          "x=u/r: 0.5+(3x-x^3)/4": (lambda x: 0.5 + (3.0 * x - x * x * x) / 4.0)(u / r)}
    out = {}
    for (a, va), (b, vb) in itertools.product(Vf.items(), fr.items()):
        out["V=Vf*f " + a + " | " + b] = ("V", va * vb)
        out["V=f*Vf " + a + " | " + b] = ("V", vb * va)
        out["F=(g*rho*Vf)*f " + a + " | " + b] = ("Ff", (va, vb))
    return out
assoc = {"(g*rho)*V": lambda gc, V: (gc * rho) * V, "g*(rho*V)": lambda gc, V: gc * (rho * V), "(g*V)*rho": lambda gc, V: (gc * V) * rho}
res = None
for t in sorted({t for t, _ in st if t > 0}):
    for i in range(len(offs)):
        x = st[(t - 1, i)]["x"][axis]; r = R; m = st[(t, i)]["m"]
        if not (-r < x - H < r): continue
        a = st[(t, i)]["a"][axis]; ok = set()
        for k, (kind, val) in vols(x, r).items():
            for an, af in assoc.items():
                if kind == "V": F = -af(g[axis], val)
                else: F = -(af(g[axis], val[0]) * val[1])
                if F * (1.0 / m) == a: ok.add((an, k))
        res = ok if res is None else res & ok
print(sorted(res))
