# random-ish grammar search: V(h) = product/quotient orderings of pi, h, h, (3r-h), 3 with several h and
# "full - dry cap" variants; prints forms matching every ESyS entry of the unit run.
import sys, math, itertools
pi = math.pi; r = 1.0e-3; H = 0.0
offs = [-3.0, -1.0, -0.999, -0.75, -0.5, -0.25, 0.0, 0.25, 0.5, 0.75, 0.999, 1.0, 1.001, 3.0]
V = {}
for f in sys.argv[1:]:
    for line in open(f):
        w = line.split()
        if w[0] == "1": V.setdefault(f, {})[int(w[1])] = float(w[16])
def caps(h):
    k = 3 * r - h; out = {}
    atoms = [("pi", pi), ("h", h), ("h", h), ("k", k)]
    for perm in itertools.permutations(range(4)):
        names = [atoms[p][0] for p in perm]; vals = [atoms[p][1] for p in perm]
        # left-to-right product then /3 ; or /3 inserted at each position
        for pos in range(5):
            v = None; nm = ""
            seq = list(zip(names, vals)); seq.insert(pos, ("/3", None))
            for n, x in seq:
                if n == "/3":
                    if v is None: v = 1 / 3; nm = "(1/3)"
                    else: v = v / 3; nm += "/3"
                else:
                    if v is None: v = x; nm = n
                    else: v = v * x; nm += "*" + n
            out[nm] = v
        out["(" + "*".join(names) + ")*(1/3)"] = vals[0] * vals[1] * vals[2] * vals[3] * (1 / 3)
        out["pi/3 first:" + "*".join(names)] = (pi / 3) * [1, 1, 1, 1][0] * 1.0 * (vals[0] * vals[1] * vals[2] * vals[3] / pi if False else 1.0)
    out["pi/3*h*h*k"] = pi / 3 * h * h * k
    out["pi/3*(h*h*k)"] = pi / 3 * (h * h * k)
    out["pi/3*(h*h)*k"] = pi / 3 * (h * h) * k
    out["pi*(h*h*k)/3"] = pi * (h * h * k) / 3
    out["pi*(h*h)*k/3"] = pi * (h * h) * k / 3
    out["(pi*h*h)*k/3"] = (pi * h * h) * k / 3
    out["pi*(h*h*r-h*h*h/3)"] = pi * (h * h * r - h * h * h / 3)
    out["pi*h*h*(r-h/3)"] = pi * h * h * (r - h / 3)
    out["pi*(r*h*h-h*h*h/3)"] = pi * (r * h * h - h * h * h / 3)
    return out
full = 4 * pi * r * r * r / 3
hs = {"r-(y-H)": lambda y: r - (y - H), "H-(y-r)": lambda y: H - (y - r), "(H-y)+r": lambda y: (H - y) + r, "2r-((y+r)-H)": lambda y: 2 * r - ((y + r) - H)}
good = None
for f, VV in V.items():
    for i, s in enumerate(offs):
        y = H + s * r
        ok = set()
        for hn, hf in hs.items():
            h = hf(y)
            if h <= 0 or h >= 2 * r:
                continue
            for cn, cv in caps(h).items():
                if cv == VV[i]: ok.add(("wet", hn, cn))
            hd = 2 * r - h
            for cn, cv in caps(hd).items():
                if full - cv == VV[i]: ok.add(("full-dry", hn, cn))
            hd2 = (y + r) - H
            for cn, cv in caps(hd2).items():
                if full - cv == VV[i]: ok.add(("full-dry2", hn, cn))
        if not (-1 < s < 1): continue
        good = ok if good is None else good & ok
        print(s, len(ok))
print(sorted(good))
