# For every (step, particle) of buoy_probe.py's state.txt, lists which candidate floating-point forms of
# the buoyancy force reproduce ESyS's acceleration exactly; prints the forms that work for all entries
# with the centre above / below / at the surface.    usage: buoy_check3.py state.txt AX AY AZ RHO H AXIS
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
full = lambda r: 4.0 * pi * r * r * r / 3.0
caps = {
  "pi*h*h*(3r-h)/3": lambda h, r: pi * h * h * (3.0 * r - h) / 3.0,
  "pi/3*h*h*(3r-h)": lambda h, r: pi / 3.0 * h * h * (3.0 * r - h),
  "(pi/3)*(h*h)*(3r-h)": lambda h, r: (pi / 3.0) * (h * h) * (3.0 * r - h),
  "pi*h*h*(r-h/3)": lambda h, r: pi * h * h * (r - h / 3.0),
  "pi*(h*h)*(3r-h)/3": lambda h, r: pi * (h * h) * (3.0 * r - h) / 3.0,
  "1/3*pi*h*h*(3r-h)": lambda h, r: 1.0 / 3.0 * pi * h * h * (3.0 * r - h),
  "pi*h*h*(3r-h)*(1/3)": lambda h, r: pi * h * h * (3.0 * r - h) * (1.0 / 3.0),
  "h*h*(3r-h)*pi/3": lambda h, r: h * h * (3.0 * r - h) * pi / 3.0,
  "pi/3*(h*h*(3r-h))": lambda h, r: pi / 3.0 * (h * h * (3.0 * r - h)),
  "pi*(h*h*(3r-h))/3": lambda h, r: pi * (h * h * (3.0 * r - h)) / 3.0,
  "pi/3*(3r*h*h-h*h*h)": lambda h, r: pi / 3.0 * (3.0 * r * h * h - h * h * h),
  "pi*(r*h*h-h*h*h/3)": lambda h, r: pi * (r * h * h - h * h * h / 3.0),
  "(pi*h*h/3)*(3r-h)": lambda h, r: (pi * h * h / 3.0) * (3.0 * r - h),
  "pi*h*h/3*(3r-h)": lambda h, r: pi * h * h / 3.0 * (3.0 * r - h),
}
fulls = {"4*pi*r^3/3": lambda r: 4.0 * pi * r * r * r / 3.0, "4/3*pi*r^3": lambda r: 4.0 / 3.0 * pi * r * r * r,
         "(4/3)*pi*r*r*r": lambda r: (4.0 / 3.0) * pi * (r * r * r), "4*pi*(r*r*r)/3": lambda r: 4.0 * pi * (r * r * r) / 3.0,
         "4/3*pi*pow(r,3)": lambda r: 4.0 / 3.0 * pi * r ** 3, "4*pi/3*r^3": lambda r: 4.0 * pi / 3.0 * r * r * r,
         "pi*r*r*r*4/3": lambda r: pi * r * r * r * 4.0 / 3.0, "(4.0/3.0)*pi*r^3": lambda r: (4.0 / 3.0) * pi * r * r * r}
vols = {}
for (cn, cf) in caps.items():
    for hn, hcalc in [("h=r-d", lambda d, r: r - d), ("h=(H+r)-x", None)]:
        if hcalc is None: continue
        vols["wet:" + cn + ":" + hn] = (lambda cf, hcalc: lambda d, r: cf(hcalc(d, r), r))(cf, hcalc)
        for fn, ff in fulls.items():
            vols["full-dry:" + cn + ":" + fn] = (lambda cf, ff: lambda d, r: ff(r) - cf(r + d, r))(cf, ff)
forces = {"(-g*rho)*V": lambda V, c: (-g[c] * rho) * V, "-(g*(rho*V))": lambda V, c: -(g[c] * (rho * V)),
          "-(g*rho*V)": lambda V, c: -((g[c] * rho) * V), "g*(-rho*V)": lambda V, c: g[c] * (-(rho * V)),
          "-(rho*V)*g": lambda V, c: -(rho * V) * g[c]}
groups = {"below": set(), "above": set(), "zero": set(), "full": set()}
first = {k: True for k in groups}
for t in ts:
    for i in range(len(offs)):
        x = st[(t - 1, i)]["x"]; d = x[axis] - H; r = R; m = st[(t, i)]["m"]
        if d >= r: continue
        if d <= -r:
            grp = "full"; cand = {(fn, frn) for fn, ff in fulls.items() for frn, fr in forces.items()
                                  if all((fr(ff(r), c) * (1.0 / m) + 0.0) == st[(t, i)]["a"][c] for c in range(3))}
        else:
            grp = "below" if d < 0 else ("zero" if d == 0 else "above")
            cand = {(vn, frn) for vn, vf in vols.items() for frn, fr in forces.items()
                    if all((fr(vf(d, r), c) * (1.0 / m) + 0.0) == st[(t, i)]["a"][c] for c in range(3))}
        if first[grp]: groups[grp] = cand; first[grp] = False
        else: groups[grp] &= cand
for k, v in groups.items():
    print(k, len(v)); [print("   ", c) for c in sorted(v)[:40]]
