# For entries with the centre below the surface: does any volume formula (from a longer list, incl. pow
# and "full minus dry cap" forms) fall inside the interval of volumes that reproduce ESyS's acceleration?
import sys, math
ax, ay, az, rho, H = [float(v) for v in sys.argv[2:7]]; axis = int(sys.argv[7]); g = [ax, ay, az]
R = 1.0e-3; pi = math.pi; P = math.pow
offs = [-3.0, -1.0, -0.999, -0.75, -0.5, -0.25, 0.0, 0.25, 0.5, 0.75, 0.999, 1.0, 1.001, 3.0]
st = {}
for line in open(sys.argv[1]):
    w = line.split()
    st[(int(w[0]), int(w[1]))] = dict(x=[float(c) for c in w[3:6]], a=[float(c) for c in w[15:18]], m=float(w[23]))
for i, s in enumerate(offs):
    p = [0.0, 0.0, 0.0]; p[axis] = H + s * R; p[(axis + 1) % 3] = (i - 7) * 3.0e-3
    st[(0, i)] = dict(x=p)
def forms(x, r):
    u = H - x; h = r + u; hd = r - u
    F = {}
    fulls = {"4pi r3/3": 4.0 * pi * r * r * r / 3.0, "4/3 pi r3": 4.0 / 3.0 * pi * r * r * r, "4/3 pi pow": 4.0 / 3.0 * pi * P(r, 3),
             "4 pi pow/3": 4.0 * pi * P(r, 3) / 3.0, "(4/3)pi(r r r)": (4.0 / 3.0) * pi * (r * r * r), "pi r3 4/3": pi * r * r * r * 4.0 / 3.0,
             "4/3 r3 pi": 4.0 / 3.0 * r * r * r * pi}
    caps = lambda h: {"pi h h (3r-h)/3": pi * h * h * (3.0 * r - h) / 3.0, "pi/3 h h (3r-h)": pi / 3.0 * h * h * (3.0 * r - h),
                      "pi pow(h,2)(3r-h)/3": pi * P(h, 2) * (3.0 * r - h) / 3.0, "pi h^2 (r-h/3)": pi * h * h * (r - h / 3.0),
                      "pi(r h^2 - h^3/3)": pi * (r * h * h - h * h * h / 3.0), "pi(r h^2 - pow(h,3)/3)": pi * (r * P(h, 2) - P(h, 3) / 3.0),
                      "pi/3(3r h^2 - h^3)": pi / 3.0 * (3.0 * r * h * h - h * h * h), "pi h/6 (3a2+h2)": pi * h / 6.0 * (3.0 * (h * (2.0 * r - h)) + h * h),
                      "1/3 pi h^2(3r-h)": 1.0 / 3.0 * pi * h * h * (3.0 * r - h), "pi*h*h*(3r-h)*(1/3)": pi * h * h * (3.0 * r - h) * (1.0 / 3.0),
                      "h h pi (3r-h)/3": h * h * pi * (3.0 * r - h) / 3.0, "(pi h h/3)(3r-h)": (pi * h * h / 3.0) * (3.0 * r - h)}
    for k, v in caps(h).items(): F["wet " + k] = v
    for fk, fv in fulls.items():
        for k, v in caps(hd).items(): F["full(" + fk + ")-dry " + k] = fv - v
    F["pi(r2 u - u3/3) + 2/3 pi r3"] = pi * (r * r * u - u * u * u / 3.0) + 2.0 / 3.0 * pi * r * r * r
    F["pi(2r3/3 + r2u - u3/3)"] = pi * (2.0 * r * r * r / 3.0 + r * r * u - u * u * u / 3.0)
    F["half + pi(r2u-u3/3)"] = 2.0 / 3.0 * pi * r * r * r + pi * (r * r * u - u * u * u / 3.0)
    F["pi/3 (2r3+3r2u-u3)"] = pi / 3.0 * (2.0 * r * r * r + 3.0 * r * r * u - u * u * u)
    F["pi (r+u)^2 (2r-u)/3"] = pi * (r + u) * (r + u) * (2.0 * r - u) / 3.0
    return F
allok = None
for t in sorted({t for t, _ in st if t > 0}):
    for i in range(len(offs)):
        x = st[(t - 1, i)]["x"][axis]; r = R; m = st[(t, i)]["m"]
        if not (-r < x - H < 0): continue
        a = st[(t, i)]["a"][axis]
        ok = {k for k, V in forms(x, r).items() if ((-g[axis] * rho) * V) * (1.0 / m) == a}
        allok = ok if allok is None else allok & ok
        print(t, offs[i], len(ok))
print(sorted(allok))
# second pass: all partially submerged entries, three associations of rho*V*g
assoc = {"(g*rho)*V": lambda gc, V: (gc * rho) * V, "g*(rho*V)": lambda gc, V: gc * (rho * V), "(g*V)*rho": lambda gc, V: (gc * V) * rho}
res = {}
for t in sorted({t for t, _ in st if t > 0}):
    for i in range(len(offs)):
        x = st[(t - 1, i)]["x"][axis]; r = R; m = st[(t, i)]["m"]
        if not (-r < x - H < r): continue
        a = st[(t, i)]["a"][axis]; grp = "below" if x - H < 0 else "above"
        ok = {(an, k) for k, V in forms(x, r).items() for an, af in assoc.items() if (-af(g[axis], V)) * (1.0 / m) == a}
        res[grp] = ok if grp not in res else res[grp] & ok
for k, v in res.items(): print(k, sorted(v)[:20])
