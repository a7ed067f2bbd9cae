#!/usr/bin/python3
"""Reference packings from ESyS-Particle 2.3.5 (Debian esys-particle 2.3.5+dfsg2-6+b1) for
statistical tests of the random packers.

Usage (from the repo root, Debian's python, no MPI):
    /usr/bin/python3 esys_scripts/reference/make_packer_stats.py SET SEED [OUTDIR]
Writes OUTDIR/<SET>_seed<SEED>.txt (OUTDIR defaults to reference_data/esys/geometry/packer_stats).
Run ONE packing per process: seedDefaultRng(SEED) is called immediately before the packer is
constructed, then generate() is called (construction alone produces 0 spheres).

File format = reference_data/esys/geometry/*.txt: '# ' header lines (exact constructor call, seed,
getNumSpheres()), '# n = N', '# columns: id tag x y z r mass', then one line per sphere in
collection iteration order, every value a Python repr.
"""
import os
import sys

import esys.lsm.geometry as g
from esys.lsm.util import Vec3, BoundingBox, BoundingSphere

# name -> (constructor source text, evaluated verbatim with g.* names in scope)
SETS = {
    "box4": "RandomBoxPacker(minRadius=0.2, maxRadius=0.5, cubicPackRadius=0.5, maxInsertFails=1000, "
            "bBox=BoundingBox(Vec3(0,0,0),Vec3(4,4,4)), circDimList=[False,False,False], tolerance=1e-3)",
    "fine3": "RandomBoxPacker(minRadius=0.1, maxRadius=0.3, cubicPackRadius=0.33, maxInsertFails=1000, "
             "bBox=BoundingBox(Vec3(0,0,0),Vec3(3,3,3)), circDimList=[False,False,False], tolerance=1e-6)",
    "circx": "RandomBoxPacker(minRadius=0.5, maxRadius=1.0, cubicPackRadius=1.1, maxInsertFails=1000, "
             "bBox=BoundingBox(Vec3(0,0,0),Vec3(6,5,5)), circDimList=[True,False,False], tolerance=1e-6)",
    "flat2d": "RandomBoxPacker(minRadius=0.2, maxRadius=0.5, cubicPackRadius=0.5, maxInsertFails=1000, "
              "bBox=BoundingBox(Vec3(0,0,0),Vec3(6,6,0)), circDimList=[False,False,False], tolerance=1e-3)",
    "sphere": "RandomSpherePacker(minRadius=0.2, maxRadius=0.5, cubicPackRadius=0.5, maxInsertFails=1000, "
              "bSphere=BoundingSphere(Vec3(0,0,0),2.5), tolerance=1e-3, do2d=False)",
    "cubic": "CubicBoxPacker(radius=0.5, bBox=BoundingBox(Vec3(0,0,0),Vec3(4,3,5)), "
             "circDimList=[False,False,False], tolerance=1e-3)",
    "cubic2d": "CubicBoxPacker(radius=0.5, bBox=BoundingBox(Vec3(0,0,0),Vec3(4,3,0)), "
               "circDimList=[False,False,False], tolerance=1e-3)",
}


def main():
    if len(sys.argv) < 3 or sys.argv[1] not in SETS:
        sys.exit("usage: make_packer_stats.py {%s} SEED [OUTDIR]" % ",".join(SETS))
    name, seed = sys.argv[1], int(sys.argv[2])
    here = os.path.dirname(os.path.abspath(__file__))
    outdir = sys.argv[3] if len(sys.argv) > 3 else os.path.join(
        here, "..", "..", "reference_data", "esys", "geometry", "packer_stats")
    os.makedirs(outdir, exist_ok=True)
    src = SETS[name]
    scope = {"RandomBoxPacker": g.RandomBoxPacker, "RandomSpherePacker": g.RandomSpherePacker,
             "CubicBoxPacker": g.CubicBoxPacker, "BoundingBox": BoundingBox,
             "BoundingSphere": BoundingSphere, "Vec3": Vec3}
    g.seedDefaultRng(seed)
    p = eval(src, scope)
    p.generate()
    rows = []
    for s in p.getSimpleSphereCollection():
        q = s.getPosn()
        rows.append((s.getId(), s.getTag(), q[0], q[1], q[2], s.getRadius(), s.getMass()))
    path = os.path.join(outdir, "%s_seed%d.txt" % (name, seed))
    with open(path, "w") as f:
        f.write("# " + src + "\n")
        f.write("# seedDefaultRng(%d) called just before construction; then generate()\n" % seed)
        f.write("# getNumSpheres() = %d\n" % p.getNumSpheres())
        f.write("# n = %d\n" % len(rows))
        f.write("# columns: id tag x y z r mass\n")
        for t in rows:
            f.write(" ".join(repr(v) for v in t) + "\n")
    print("wrote", path, len(rows))


if __name__ == "__main__":
    main()
