# Volume forms vs ESyS's unit-mass, unit-density, |g|=1 run (a_y = V exactly): prints matches per form.
import sys, math, itertools
pi = math.pi; P = math.pow; r = 1.0e-3; H = 0.0
offs = [-3.0, -1.0, -0.999, -0.75, -0.5, -0.25, 0.0, 0.25, 0.5, 0.75, 0.999, 1.0, 1.001, 3.0]
V = {}
for line in open(sys.argv[1]):
    w = line.split()
    if w[0] == "1": V[int(w[1])] = float(w[16])
def cands(y):
    u = H - y; d = y - H
    hs = {"h=r-d": r - d, "h=H-(y-r)": H - (y - r), "h=(H-y)+r": (H - y) + r, "h=r+u": r + u}
    out = {}
    for hn, h in hs.items():
        hd = 2 * r - h
        c = {"pi*h*h*(3r-h)/3": pi * h * h * (3 * r - h) / 3, "pi/3*h*h*(3r-h)": pi / 3 * h * h * (3 * r - h), "pi*h*h*(r-h/3)": pi * h * h * (r - h / 3),
             "pi*(r*h*h-h*h*h/3)": pi * (r * h * h - h * h * h / 3), "1/3*pi*h*h*(3r-h)": 1 / 3 * pi * h * h * (3 * r - h),
             "(pi*h*h/3)*(3r-h)": (pi * h * h / 3) * (3 * r - h), "pi*h*h/3*(3r-h)": pi * h * h / 3 * (3 * r - h), "h*h*(3r-h)*pi/3": h * h * (3 * r - h) * pi / 3,
             "pi*pow(h,2)*(3r-h)/3": pi * P(h, 2) * (3 * r - h) / 3, "pi*(3*r*h*h-pow(h,3))/3": pi * (3 * r * h * h - P(h, 3)) / 3,
             "pi*h*h*(3*r-h)*(1/3)": pi * h * h * (3 * r - h) * (1 / 3), "(1/3)*pi*pow(h,2)*(3r-h)": (1 / 3) * pi * P(h, 2) * (3 * r - h)}
        for k, v in c.items(): out[hn + " wet " + k] = v
        full = 4 / 3 * pi * r * r * r
        for k, v in {"4/3*pi*r^3": 4 / 3 * pi * r * r * r, "4*pi*r^3/3": 4 * pi * r * r * r / 3, "4/3*pi*pow(r,3)": 4 / 3 * pi * P(r, 3),
                     "(4/3)*pi*(r*r*r)": (4 / 3) * pi * (r * r * r)}.items():
            out[hn + " full " + k] = v
            out[hn + " full-dry " + k] = v - pi * hd * hd * (3 * r - hd) / 3
            out[hn + " full-dry(pi/3) " + k] = v - pi / 3 * hd * hd * (3 * r - hd)
    return out
for i, s in enumerate(offs):
    y = H + s * r
    ok = [k for k, v in cands(y).items() if v == V[i]]
    print(s, repr(V[i]), len(ok), ok[:6])
