# Brute force over expanded polynomial forms of the submerged volume, per entry group (see buoy_check3.py).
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
def mk():
    V = {}
    # u = depth of the centre below the surface (positive when submerged), several ways to compute it
    us = {"u=H-x": lambda x: H - x, "u=-(x-H)": lambda x: -(x - H)}
    hs = {"h=r+u": lambda u, r: r + u, "h=u+r": lambda u, r: u + r}
    capf = {
      "pi*h*h*(3r-h)/3": lambda h, r: pi * h * h * (3.0 * r - h) / 3.0,
      "pi/3*h*h*(3r-h)": lambda h, r: pi / 3.0 * h * h * (3.0 * r - h),
      "pi*h*h*(r-h/3)": lambda h, r: pi * h * h * (r - h / 3.0),
      "pi*(h*h)*(3r-h)/3": lambda h, r: pi * (h * h) * (3.0 * r - h) / 3.0,
      "(pi*h*h/3)*(3r-h)": lambda h, r: (pi * h * h / 3.0) * (3.0 * r - h),
      "pi*h*h/3*(3r-h)": lambda h, r: pi * h * h / 3.0 * (3.0 * r - h),
      "h*h*pi*(3r-h)/3": lambda h, r: h * h * pi * (3.0 * r - h) / 3.0,
      "pi*(3r-h)*h*h/3": lambda h, r: pi * (3.0 * r - h) * h * h / 3.0,
      "(3r-h)*h*h*pi/3": lambda h, r: (3.0 * r - h) * h * h * pi / 3.0,
      "pi*h*h*(3r-h)*(1/3)": lambda h, r: pi * h * h * (3.0 * r - h) * (1.0 / 3.0),
    }
    for (un, uf), (hn, hf), (cn, cf) in itertools.product(us.items(), hs.items(), capf.items()):
        V[un + "," + hn + "," + cn] = (lambda uf, hf, cf: lambda x, r: cf(hf(uf(x), r), r))(uf, hf, cf)
    polys = {
      "pi/3*(2r^3+3r^2u-u^3)": lambda u, r: pi / 3.0 * (2.0 * r * r * r + 3.0 * r * r * u - u * u * u),
      "pi*(2r^3+3r^2u-u^3)/3": lambda u, r: pi * (2.0 * r * r * r + 3.0 * r * r * u - u * u * u) / 3.0,
      "pi*(2/3r^3+r^2u-u^3/3)": lambda u, r: pi * (2.0 / 3.0 * r * r * r + r * r * u - u * u * u / 3.0),
      "pi*(r^2u-u^3/3+2r^3/3)": lambda u, r: pi * (r * r * u - u * u * u / 3.0 + 2.0 * r * r * r / 3.0),
      "full/2+pi*(r^2u-u^3/3)": lambda u, r: 4.0 * pi * r * r * r / 3.0 / 2.0 + pi * (r * r * u - u * u * u / 3.0),
      "pi*(r+u)^2*(2r-u)/3": lambda u, r: pi * (r + u) * (r + u) * (2.0 * r - u) / 3.0,
      "pi/3*(r+u)^2*(2r-u)": lambda u, r: pi / 3.0 * (r + u) * (r + u) * (2.0 * r - u),
      "pi*(r+u)*(r+u)*(2r-u)/3": lambda u, r: pi * ((r + u) * (r + u)) * (2.0 * r - u) / 3.0,
      "pi*(r-(-u))^2*(2r+(-u))/3": lambda u, r: pi * (r - (-u)) * (r - (-u)) * (2.0 * r + (-u)) / 3.0,
    }
    for (un, uf), (pn, pf) in itertools.product(us.items(), polys.items()):
        V[un + "," + pn] = (lambda uf, pf: lambda x, r: pf(uf(x), r))(uf, pf)
    return V
vols = mk()
forces = {"(-g*rho)*V": lambda V, c: (-g[c] * rho) * V, "-(g*rho*V)": lambda V, c: -((g[c] * rho) * V), "-(g*(rho*V))": lambda V, c: -(g[c] * (rho * V))}
groups = {}
for t in ts:
    for i in range(len(offs)):
        x = st[(t - 1, i)]["x"][axis]; r = R; m = st[(t, i)]["m"]; d = x - H
        if d >= r or d <= -r: continue
        grp = "below" if d < 0 else ("zero" if d == 0 else "above")
        cand = {(vn, frn) for vn, vf in vols.items() for frn, fr in forces.items()
                if all((fr(vf(x, r), c) * (1.0 / m) + 0.0) == st[(t, i)]["a"][c] for c in range(3))}
        groups[grp] = cand if grp not in groups else groups[grp] & cand
allg = set.intersection(*groups.values())
for k, v in groups.items():
    print(k, len(v)); [print("   ", c) for c in sorted(v)[:20]]
print("ALL", sorted(allg))
