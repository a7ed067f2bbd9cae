# which computation of the submerged depth h (with V = pi*h*h*(3r-h)/3 etc.) reproduces all entries
import sys, math
pi = math.pi; r = 1.0e-3; H = 0.0
offs = [-3.0, -1.0, -0.999, -0.75, -0.5, -0.25, 0.0, 0.25, 0.5, 0.75, 0.999, 1.0, 1.001, 3.0]
V = {}
for line in open(sys.argv[1]):
    w = line.split()
    if w[0] == "1": V[int(w[1])] = float(w[16])
hs = {"r-(y-H)": lambda y: r - (y - H), "2r-((y+r)-H)": lambda y: 2 * r - ((y + r) - H), "2r-(y+r-H)": lambda y: 2 * r - (y + r - H),
      "H-(y-r)": lambda y: H - (y - r), "(r+r)-((y+r)-H)": lambda y: (r + r) - ((y + r) - H), "2r-(y-H+r)": lambda y: 2 * r - (y - H + r),
      "2*r-(y+r)+H": lambda y: 2 * r - (y + r) + H, "H-y+r": lambda y: H - y + r, "(H-y)+r": lambda y: (H - y) + r}
vs = {"pi*h*h*(3r-h)/3": lambda h: pi * h * h * (3 * r - h) / 3, "pi/3*h*h*(3r-h)": lambda h: pi / 3 * h * h * (3 * r - h),
      "pi*h*h*(r-h/3)": lambda h: pi * h * h * (r - h / 3), "1/3*pi*h*h*(3r-h)": lambda h: 1 / 3 * pi * h * h * (3 * r - h),
      "(pi*h*h/3)*(3r-h)": lambda h: (pi * h * h / 3) * (3 * r - h), "h*h*(3r-h)*pi/3": lambda h: h * h * (3 * r - h) * pi / 3,
      "pi*h*h*(3r-h)*(1/3)": lambda h: pi * h * h * (3 * r - h) * (1 / 3), "pi*(r*h*h-h*h*h/3)": lambda h: pi * (r * h * h - h * h * h / 3),
      "pi*h*h/3*(3r-h)": lambda h: pi * h * h / 3 * (3 * r - h)}
full = 4 * pi * r * r * r / 3
for hn, hf in hs.items():
    for vn, vf in vs.items():
        bad = []
        for i, s in enumerate(offs):
            y = H + s * r; h = hf(y)
            v = 0.0 if h <= 0 else (full if h >= 2 * r else vf(h))
            if v != V[i]: bad.append(s)
        if len(bad) < 3: print(hn, vn, "mismatch at", bad)
