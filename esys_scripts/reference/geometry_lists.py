#!/usr/bin/python3
"""Reference particle lists from ESyS-Particle 2.3.5 (Debian esys-particle 2.3.5+dfsg2-6+b1,
reports itself as 2.3.4) geometry classes.

Runs with Debian's python WITHOUT MPI (esys.lsm.geometry imports fine on its own):
    /usr/bin/python3 esys_scripts/reference/geometry_lists.py [OUTDIR]
OUTDIR defaults to reference_data/esys/geometry (relative to the repo root).

Every file: header lines starting with '#' (class, arguments, seed), then one line per sphere in
collection iteration order:  id tag x y z r mass   (Python repr of the doubles = shortest exact repr).

RandomBoxPacker/RandomSpherePacker/CubicBoxPacker use the process-global Mersenne twister
(boost::mt19937; fresh process state == seedDefaultRng(5489)). Each random case below calls
seedDefaultRng(seed) immediately before construction, so every file is reproducible in isolation.
"""
import os
import sys
import math

import esys.lsm.geometry as g
from esys.lsm.util import Vec3, BoundingBox, BoundingSphere


def rows(coll):
    out = []
    for s in coll:
        p = s.getPosn()
        out.append((s.getId(), s.getTag(), p[0], p[1], p[2], s.getRadius(), s.getMass()))
    return out


def write(outdir, name, header, lst):
    with open(os.path.join(outdir, name + ".txt"), "w") as f:
        for h in header:
            f.write("# " + h + "\n")
        f.write("# n = %d\n" % len(lst))
        f.write("# columns: id tag x y z r mass\n")
        for t in lst:
            f.write(" ".join(repr(v) for v in t) + "\n")


O = g.Orientation

LATTICE_CASES = [
    # name, class, args (dimCount, radius[, orientation]), translate or None
    ("simpleblock_2x3x4_r1", "SimpleBlock", ([2, 3, 4], 1.0), None),
    ("simpleblock_3x2x1_r0.3_2d", "SimpleBlock", ([3, 2, 1], 0.3), None),
    ("simpleblock_4x3x2_r0.123_translated", "SimpleBlock", ([4, 3, 2], 0.123), (0.1, -0.2, 0.3)),
    ("cubicblock_3x3x4_r0.5_default", "CubicBlock", ([3, 3, 4], 0.5), None),
    ("cubicblock_2x3x4_r1.37_XYZ", "CubicBlock", ([2, 3, 4], 1.37, O.XYZ), None),
    ("cubicblock_3x4x1_r0.3_2d", "CubicBlock", ([3, 4, 1], 0.3), None),
    ("cubicblock_2x2x3_r0.7_ZYX", "CubicBlock", ([2, 2, 3], 0.7, O.ZYX), None),
    ("hexagblock_3x3x4_r0.5_default", "HexagBlock", ([3, 3, 4], 0.5), None),
    ("hexagblock_2x3x4_r0.00123_YZX", "HexagBlock", ([2, 3, 4], 0.00123, O.YZX), None),
    ("hexagblock_4x3x1_r1_2d", "HexagBlock", ([4, 3, 1], 1.0), None),
    ("hexagblock_3x2x2_r0.7_translated", "HexagBlock", ([3, 2, 2], 0.7), (0.1, 0.2, 0.3)),
]

PACKER_CASES = [
    # name, seed, ctor-callable, description
    ("cubicboxpacker_r0.5_box3", 5489,
     lambda: g.CubicBoxPacker(0.5, BoundingBox(Vec3(0, 0, 0), Vec3(3, 3, 3))),
     "CubicBoxPacker(0.5, BoundingBox((0,0,0),(3,3,3)))"),
    ("cubicboxpacker_r0.5_box3_2d", 5489,
     lambda: g.CubicBoxPacker(0.5, BoundingBox(Vec3(0, 0, 0), Vec3(3, 3, 0))),
     "CubicBoxPacker(0.5, BoundingBox((0,0,0),(3,3,0)))"),
    ("randomboxpacker_small_seed5489", 5489,
     lambda: g.RandomBoxPacker(0.2, 0.5, 0.5, 100, BoundingBox(Vec3(0, 0, 0), Vec3(3, 3, 3))),
     "RandomBoxPacker(0.2, 0.5, 0.5, 100, BoundingBox((0,0,0),(3,3,3)))  [defaults circ=[F,F,F], tol=0.001]"),
    ("randomboxpacker_small_seed42", 42,
     lambda: g.RandomBoxPacker(0.2, 0.5, 0.5, 100, BoundingBox(Vec3(0, 0, 0), Vec3(3, 3, 3))),
     "RandomBoxPacker(0.2, 0.5, 0.5, 100, BoundingBox((0,0,0),(3,3,3)))"),
    ("randomboxpacker_offset_tol1e-6_seed1", 1,
     lambda: g.RandomBoxPacker(0.1, 0.3, 0.33, 200, BoundingBox(Vec3(-1, 2, 0.5), Vec3(1.5, 4.5, 2.5)),
                               [False, False, False], 1e-6),
     "RandomBoxPacker(0.1, 0.3, 0.33, 200, BoundingBox((-1,2,0.5),(1.5,4.5,2.5)), [F,F,F], 1e-6)"),
    ("randomboxpacker_circx_seed5489", 5489,
     lambda: g.RandomBoxPacker(0.5, 1.0, 1.1, 1000, BoundingBox(Vec3(0, 0, 0), Vec3(6, 5, 5)),
                               [True, False, False], 1e-6),
     "RandomBoxPacker(0.5, 1.0, 1.1, 1000, BoundingBox((0,0,0),(6,5,5)), [T,F,F], 1e-6)"),
    ("randomboxpacker_2d_seed5489", 5489,
     lambda: g.RandomBoxPacker(0.2, 0.5, 0.5, 200, BoundingBox(Vec3(0, 0, 0), Vec3(4, 3, 0))),
     "RandomBoxPacker(0.2, 0.5, 0.5, 200, BoundingBox((0,0,0),(4,3,0)))  [2D]"),
    ("randomboxpacker_lattice_only_seed5489", 5489,
     lambda: g.RandomBoxPacker(0.01, 0.01, 0.5, 0, BoundingBox(Vec3(0, 0, 0), Vec3(4, 3, 3))),
     "RandomBoxPacker(0.01, 0.01, 0.5, 0, BoundingBox((0,0,0),(4,3,3)))  [seed lattice only]"),
    ("randomspherepacker_seed5489", 5489,
     lambda: g.RandomSpherePacker(0.2, 0.5, 0.5, 100, BoundingSphere(Vec3(0, 0, 0), 1.5)),
     "RandomSpherePacker(0.2, 0.5, 0.5, 100, BoundingSphere((0,0,0),1.5))  [defaults tol=0.001, do2d=False]"),
]


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    outdir = sys.argv[1] if len(sys.argv) > 1 else os.path.join(here, "..", "..", "reference_data", "esys", "geometry")
    os.makedirs(outdir, exist_ok=True)
    for name, cls, args, tr in LATTICE_CASES:
        b = getattr(g, cls)(*args)
        desc = "%s(%s)" % (cls, ", ".join(str(a) for a in args))
        if tr is not None:
            b.translate(Vec3(*tr))
            desc += " then translate(Vec3%s)" % (tr,)
        bb = b.getBBox()
        write(outdir, name, [desc, "getBBox min %r max %r" % (tuple(bb.getMinPt()), tuple(bb.getMaxPt()))], rows(b))
    for name, seed, ctor, desc in PACKER_CASES:
        g.seedDefaultRng(seed)
        p = ctor()
        p.generate()
        write(outdir, name, [desc, "seedDefaultRng(%d) called just before construction" % seed,
                             "getNumSpheres() = %d" % p.getNumSpheres()], rows(p.getSimpleSphereCollection()))
    print("wrote", len(LATTICE_CASES) + len(PACKER_CASES), "files to", outdir)


if __name__ == "__main__":
    main()
