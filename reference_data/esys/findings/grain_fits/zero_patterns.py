"""Which exact zeros of d_j = p_j - p_1 make Sphere3D::FillInWP fail where the geometry has a
tangent sphere: every one- and two-zero pattern, 120 packing-like cases each (spheres r 0.1-0.3
clear of the plane), wall normals +-x, +-y, +-z through the origin. Prints the patterns where
ESyS and the geometric model disagree (grain_fits.md §2)."""
import itertools, random
from common import oracle, geo_ok

random.seed(5)
ENTS = [(j, c) for j in (1, 2) for c in range(3)]
name = lambda zs: ",".join("d%d.%s" % (j + 1, "xyz"[c]) for j, c in zs)
for sign in (1.0, -1.0):
    for axis in range(3):
        n = [0.0] * 3; n[axis] = sign
        bad = []
        for k in (1, 2):
            for zs in itertools.combinations(ENTS, k):
                agree = e_ok = g_ok = 0
                for _ in range(120):
                    ps = [[random.uniform(0.2, 1.2) for _ in range(3)] for _ in range(3)]
                    rs = [random.uniform(0.1, 0.3) for _ in range(3)]
                    for p, r in zip(ps, rs):
                        p[axis] = sign * max(p[axis], r + 0.01)
                    for j, c in zs:
                        ps[j][c] = ps[0][c]
                    ok = oracle.fillinwp3(ps[0], ps[1], ps[2], [0, 0, 0], n, *rs)[0]
                    g = geo_ok(ps, rs, [0, 0, 0], n)
                    agree += ok == g; e_ok += ok; g_ok += g
                if agree < 120:
                    bad.append((name(zs), "esys ok %d" % e_ok, "geometry ok %d" % g_ok))
        print("normal %+g%s:" % (sign, "xyz"[axis]), bad)
