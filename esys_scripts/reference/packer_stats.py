#!/usr/bin/env python3
"""Summary statistics of the ESyS reference packings in reference_data/esys/geometry/packer_stats/
and (re)generation of that directory's README.md. Plain python3, no numpy.

Usage (from anywhere):  python3 esys_scripts/reference/packer_stats.py [DIR]
Prints the tables and rewrites DIR/README.md.

Per file:
  N           number of spheres
  phi         solid fraction: sum(4/3 pi r^3)/box volume (3D box sets), sum(pi r^2)/(x*y area) (2D sets),
              sum(4/3 pi r^3)/(4/3 pi R^3) for the bounding-sphere set
  mean_r      mean radius
  r_q1/q2/q3  radius quartiles, linear interpolation between order statistics
              (statistics.quantiles(method='inclusive') == numpy.percentile default)
  f_small     fraction of radii strictly below minR + 0.1*(maxR-minR)
  z_touch     mean number of touching neighbours per sphere, 2*(#pairs with |ci-cj|-ri-rj < 1e-9*maxR)/N;
              for circx the x separation is also taken across the periodic image (period 6, minimum image)
  max_ovl     max over all pairs of ri+rj-|ci-cj| (signed: > 0 means overlap; same periodic rule)
Extra (not a table column, reported in the notes): max_out = how far any sphere sticks out of its
domain (box faces of non-periodic, non-zero-size dims; the bounding sphere), < 0 means strictly inside.
Per set: mean and sample standard deviation (n-1) over seeds.
"""
import glob
import math
import os
import re
import statistics
import subprocess
import sys
import datetime

# set -> (kind, minR, maxR, domain, periodic_x_period or None, description of seeds)
SETS = {
    "box4": ("box3d", 0.2, 0.5, ((0, 0, 0), (4, 4, 4)), None),
    "fine3": ("box3d", 0.1, 0.3, ((0, 0, 0), (3, 3, 3)), None),
    "circx": ("box3d", 0.5, 1.0, ((0, 0, 0), (6, 5, 5)), 6.0),
    "flat2d": ("box2d", 0.2, 0.5, ((0, 0, 0), (6, 6, 0)), None),
    "sphere": ("sphere", 0.2, 0.5, ((0, 0, 0), 2.5), None),
    "cubic": ("box3d", 0.5, 0.5, ((0, 0, 0), (4, 3, 5)), None),
    "cubic2d": ("box2d", 0.5, 0.5, ((0, 0, 0), (4, 3, 0)), None),
}
COLS = ["N", "phi", "mean_r", "r_q1", "r_q2", "r_q3", "f_small", "z_touch", "max_ovl"]


def read(path):
    header, rows = [], []
    with open(path) as f:
        for line in f:
            if line.startswith("#"):
                header.append(line[1:].strip())
            elif line.strip():
                v = line.split()
                rows.append((float(v[2]), float(v[3]), float(v[4]), float(v[5])))
    return header, rows


def stats(setname, rows):
    kind, rmin, rmax, dom, per = SETS[setname]
    n = len(rows)
    r = sorted(t[3] for t in rows)
    if kind == "box3d":
        (x0, y0, z0), (x1, y1, z1) = dom
        phi = sum(4.0 / 3.0 * math.pi * x ** 3 for x in r) / ((x1 - x0) * (y1 - y0) * (z1 - z0))
    elif kind == "box2d":
        (x0, y0, _), (x1, y1, _) = dom
        phi = sum(math.pi * x ** 2 for x in r) / ((x1 - x0) * (y1 - y0))
    else:
        phi = sum(x ** 3 for x in r) / dom[1] ** 3
    q1, q2, q3 = statistics.quantiles(r, n=4, method="inclusive") if n > 1 else (r[0],) * 3
    thr = rmin + 0.1 * (rmax - rmin)
    f_small = sum(1 for x in r if x < thr) / n
    eps = 1e-9 * rmax
    touch = 0
    max_ovl = -math.inf
    for i in range(n):
        xi, yi, zi, ri = rows[i]
        for j in range(i + 1, n):
            xj, yj, zj, rj = rows[j]
            dx = xi - xj
            if per is not None:
                dx -= per * round(dx / per)
            d = math.sqrt(dx * dx + (yi - yj) ** 2 + (zi - zj) ** 2)
            gap = d - ri - rj
            if gap < eps:
                touch += 1
            if -gap > max_ovl:
                max_ovl = -gap
    # containment
    out = -math.inf
    if kind == "sphere":
        c, R = dom
        for x, y, z, rr in rows:
            out = max(out, math.sqrt((x - c[0]) ** 2 + (y - c[1]) ** 2 + (z - c[2]) ** 2) + rr - R)
    else:
        lo, hi = dom
        for p in rows:
            for k in range(3):
                if (k == 0 and per is not None) or hi[k] == lo[k]:
                    continue
                out = max(out, lo[k] - (p[k] - p[3]), (p[k] + p[3]) - hi[k])
        if kind == "box2d":
            out = max([out] + [abs(p[2]) for p in rows])  # z must be 0
    return {"N": n, "phi": phi, "mean_r": sum(r) / n, "r_q1": q1, "r_q2": q2, "r_q3": q3,
            "f_small": f_small, "z_touch": 2.0 * touch / n, "max_ovl": max_ovl, "max_out": out}


def fmt(c, v):
    if c == "N":
        return "%d" % v if float(v).is_integer() else "%.2f" % v
    if c == "max_ovl":
        return "%.3e" % v
    return "%.5f" % v


def esys_version():
    try:
        out = subprocess.run(["dpkg-query", "-W", "-f=${Version}", "esys-particle"],
                             capture_output=True, text=True).stdout.strip()
        return out or "unknown"
    except OSError:
        return "unknown"


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    d = sys.argv[1] if len(sys.argv) > 1 else os.path.join(here, "..", "..", "reference_data", "esys", "geometry",
                                                            "packer_stats")
    d = os.path.normpath(d)
    md = []
    summary = []
    notes = []
    for s in SETS:
        files = glob.glob(os.path.join(d, "%s_seed*.txt" % s))
        files.sort(key=lambda p: int(re.search(r"_seed(\d+)\.txt$", p).group(1)))
        if not files:
            continue
        header = read(files[0])[0]
        md.append("### %s\n\n`%s`\n" % (s, header[0]))
        md.append("| seed | " + " | ".join(COLS) + " |")
        md.append("|---:|" + "---:|" * len(COLS))
        per_seed = []
        for p in files:
            seed = int(re.search(r"_seed(\d+)\.txt$", p).group(1))
            st = stats(s, read(p)[1])
            per_seed.append(st)
            md.append("| %d | " % seed + " | ".join(fmt(c, st[c]) for c in COLS) + " |")
            print(s, seed, " ".join("%s=%s" % (c, fmt(c, st[c])) for c in COLS), "max_out=%.3e" % st["max_out"])
        means = {c: statistics.mean(x[c] for x in per_seed) for c in COLS}
        sds = {c: (statistics.stdev(x[c] for x in per_seed) if len(per_seed) > 1 else float("nan")) for c in COLS}
        md.append("| **mean** | " + " | ".join(fmt(c, means[c]) for c in COLS) + " |")
        md.append("| **std** | " + " | ".join(("n/a" if math.isnan(sds[c]) else
                                                 ("%.3e" % sds[c] if c == "max_ovl" else "%.5f" % sds[c]))
                                                for c in COLS) + " |")
        md.append("")
        summary.append((s, len(per_seed), means, sds))
        notes.append("%s: max_out (worst domain protrusion over seeds) = %.3e" % (s, max(x["max_out"] for x in per_seed)))
    # summary table
    sm = ["| set | seeds | " + " | ".join(COLS) + " |", "|---|---:|" + "---|" * len(COLS)]
    for s, k, m, sd in summary:
        cells = []
        for c in COLS:
            if math.isnan(sd[c]):
                cells.append(fmt(c, m[c]))
            elif c == "max_ovl":
                cells.append("%.2e ± %.1e" % (m[c], sd[c]))
            elif c == "N":
                cells.append("%.1f ± %.1f" % (m[c], sd[c]))
            else:
                cells.append("%.4f ± %.4f" % (m[c], sd[c]))
        sm.append("| %s | %d | " % (s, k) + " | ".join(cells) + " |")
    print("\n".join(sm))
    print("\n".join(notes))
    with open(os.path.join(d, "README.md"), "w") as f:
        f.write(README_HEAD.format(version=esys_version(), date=datetime.date.today().isoformat(),
                                   doc=__doc__.split("Per file:\n")[1].split("Extra")[0].rstrip()))
        f.write("## Summary (mean ± sample std over seeds)\n\n" + "\n".join(sm) + "\n\n")
        f.write("Domain protrusion check (`max_out`, > 0 would mean a sphere sticks out of its domain):\n\n")
        f.write("".join("- " + x + "\n" for x in notes) + "\n")
        f.write(README_NOTES)
        f.write("## Per-seed tables\n\n" + "\n".join(md) + "\n")


README_HEAD = """# ESyS-Particle packer reference packings (for statistical tests)

## Provenance

- Made by the real ESyS-Particle geometry module: Debian package `esys-particle {version}` (it reports itself as 2.3.4),
  run in Debian's `/usr/bin/python3` without MPI. No ESyS source code was read; the module was only called.
- Date generated: {date} (UTC).
- Generator: `esys_scripts/reference/make_packer_stats.py SET SEED` writes `<SET>_seed<SEED>.txt`. It calls
  `seedDefaultRng(SEED)` right before the constructor, then `generate()`. Construction on its own gives 0 spheres.
  Every file comes from its own fresh process. `esys_scripts/reference/make_packer_stats.sh` makes them all (one
  process at a time) and then runs `esys_scripts/reference/packer_stats.py`, which writes this README.
- Command lines, run from the repo root:
  - `/usr/bin/python3 esys_scripts/reference/make_packer_stats.py box4 1`, and likewise for box4/circx/flat2d/sphere with seeds
    1..10 and fine3 with seeds 1..6
  - `/usr/bin/python3 esys_scripts/reference/make_packer_stats.py cubic 1`, and the same for `cubic2d 1` (no RNG used)
  - `python3 esys_scripts/reference/packer_stats.py`
- File format: the same as `../*.txt`. The `#` header lines hold the exact constructor call (keyword names as in the Boost.Python
  signatures), the seed, `getNumSpheres()` and `n`. Then comes `# columns: id tag x y z r mass`, then one line per sphere in
  collection order. All values are Python `repr` floats, so they are bit-exact.
- Every file took < 0.2 s to make, so no set was shrunk.

## Statistics definitions

```
{doc}
```

"""

README_NOTES = """## Notes (checked when generating)

- Determinism: `box4` seed 1 was generated twice, each time in a fresh process, and the two files were byte-identical (md5 equal).
  `fine3` seed 3 run twice was also identical. `circx` with seed 5489 gives exactly the same data lines as
  `../randomboxpacker_circx_seed5489.txt`. `cubic` does not depend on the seed: seed 7 gives the same spheres as seed 1.
- Almost every touching pair is an exact contact (|gap| < 1e-12). With tolerance 1e-3 (`box4`, `flat2d`, `sphere`), 0-4 pairs
  per file overlap for real, by up to about 1e-3 (= the tolerance). That is where the 1e-4 scale of `max_ovl` comes from.
  `z_touch` counts those pairs as touching. With tolerance 1e-6, `fine3` seed 6 has 6 pairs overlapping by up to 4.7e-8 and
  `circx` has none above 1e-9. Many seeds have no such pair, so `max_ovl` is heavy-tailed across seeds (std > mean). Do not test it by mean±std;
  test it against the bound max_ovl <= tolerance.
- Boundaries: spheres also stick out of the domain by up to about the tolerance (`box4` up to 9.8e-4 past a box face, `sphere`
  up to 8.0e-4 past the bounding sphere). In `flat2d`, `fine3` and `circx` no sphere sticks out (worst case exactly 0 =
  touching a face). All 2D discs have z = 0 exactly.
- `circx`: x is periodic. Sphere centres lie in [0, 6), but spheres extend past x = 0 and x = 6 (x extent about [-0.8, 6.7]).
  In every seed, 12-19 contacts cross the periodic x boundary (min-image); without them `z_touch` would be lower.
- `CubicBoxPacker` is not a simple-cubic lattice. It gives the same staggered close-packed lattice that RandomBoxPacker uses for
  its seed spheres (first sphere at (r,r,r); neighbour offsets such as (r, 2r*sqrt(2/3), r/sqrt(3)) and (0,0,r*sqrt(3)); see the first
  rows of `cubic_seed1.txt`). So 4x3x5 with r = 0.5 holds 45 spheres, with
  z_touch = 7.1. `cubic2d` is a hexagonal 2D layer: 11 discs in 4x3, where the last column has lost the sphere that would stick out.
- Quartiles of `cubic`/`cubic2d` are trivially r; `f_small` = 0 there because the threshold is minR + 0 = r and `<` is strict.

"""

if __name__ == "__main__":
    main()
