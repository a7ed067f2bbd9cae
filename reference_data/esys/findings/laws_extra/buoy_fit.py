# Searches floating-point forms of the submerged volume against buoy_many.py outputs (state.txt: id y r ax ay az);
# reports, per branch (centre below / above the surface), the forms that match every entry.
import sys, math, itertools
pi = math.pi
data = []
for f, H in zip(sys.argv[1::2], sys.argv[2::2]):
    for line in open(f):
        w = line.split(); data.append((float(H), float(w[1]), float(w[2]), float(w[4])))
def capforms(h, r):
    k = 3 * r - h; out = {}
    atoms = [("pi", pi), ("h", h), ("h", h), ("k", k)]
    for perm in set(itertools.permutations(range(4))):
        names = [atoms[p][0] for p in perm]; vals = [atoms[p][1] for p in perm]
        for pos in range(5):
            seq = list(zip(names, vals)); seq.insert(pos, ("/3", None)); v = None; nm = ""
            for n, x in seq:
                if n == "/3":
                    v = (1 / 3) if v is None else v / 3; nm += "/3" if nm else "(1/3)"
                else:
                    v = x if v is None else v * x; nm += ("*" if nm else "") + n
            out[nm] = v
    out["pi/3*h*h*k"] = pi / 3 * h * h * k
    out["pi/3*(h*h*k)"] = pi / 3 * (h * h * k)
    out["pi/3*(h*h)*k"] = pi / 3 * (h * h) * k
    out["pi*(h*h*k)/3"] = pi * (h * h * k) / 3
    out["pi*(h*h)*k/3"] = pi * (h * h) * k / 3
    out["pi*h*h*(r-h/3)"] = pi * h * h * (r - h / 3)
    out["pi*(r*h*h-h*h*h/3)"] = pi * (r * h * h - h * h * h / 3)
    out["pi/3*(3*r*h*h-h*h*h)"] = pi / 3 * (3 * r * h * h - h * h * h)
    out["pi*h*h*k*(1/3)"] = pi * h * h * k * (1 / 3)
    return out
fulls = lambda r: {"4/3*pi*r*r*r": 4 / 3 * pi * r * r * r, "4*pi*r*r*r/3": 4 * pi * r * r * r / 3, "(4/3)*pi*(r*r*r)": (4 / 3) * pi * (r * r * r),
                   "4/3*pi*pow(r,3)": 4 / 3 * pi * math.pow(r, 3), "4*pi/3*r*r*r": 4 * pi / 3 * r * r * r, "pi*r*r*r*4/3": pi * r * r * r * 4 / 3,
                   "4*pi*pow(r,3)/3": 4 * pi * math.pow(r, 3) / 3, "4/3*r*r*r*pi": 4 / 3 * r * r * r * pi}
hwet = {"r-(y-H)": lambda y, r, H: r - (y - H), "H-(y-r)": lambda y, r, H: H - (y - r), "(H-y)+r": lambda y, r, H: (H - y) + r,
        "2r-((y+r)-H)": lambda y, r, H: 2 * r - ((y + r) - H), "(H+r)-y": lambda y, r, H: (H + r) - y}
hdry = {"(y+r)-H": lambda y, r, H: (y + r) - H, "r+(y-H)": lambda y, r, H: r + (y - H), "r-(H-y)": lambda y, r, H: r - (H - y),
        "2r-h(r-(y-H))": lambda y, r, H: 2 * r - (r - (y - H)), "y-(H-r)": lambda y, r, H: y - (H - r)}
groups = {}
for H, y, r, a in data:
    d = y - H
    if d <= -r or d >= r:
        groups.setdefault("outside", []).append(({"ok"} if (a == 0.0 and d >= r) or (d <= -r and a in fulls(r).values()) else set(), (y, r, a)))
        continue
    ok = set()
    for hn, hf in hwet.items():
        for cn, cv in capforms(hf(y, r, H), r).items():
            if cv == a: ok.add("wet h=" + hn + " V=" + cn)
    for hn, hf in hdry.items():
        caps = capforms(hf(y, r, H), r)
        for fn, fv in fulls(r).items():
            for cn, cv in caps.items():
                if fv - cv == a: ok.add("full-dry hd=" + hn + " full=" + fn + " V=" + cn)
    grp = "below" if d < 0 else ("zero" if d == 0 else "above")
    groups.setdefault(grp, []).append((ok, (y, r, a)))
for g, lst in groups.items():
    inter = set.intersection(*[o for o, _ in lst])
    print(g, len(lst), "entries; forms matching all:", len(inter))
    for k in sorted(inter)[:15]: print("    ", k)
    if not inter:
        # best forms
        from collections import Counter
        c = Counter(k for o, _ in lst for k in o)
        for k, n in c.most_common(5): print("   best", n, k)
