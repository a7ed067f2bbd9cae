# Converts a packing CSV of the shared column case (case frame: x run-out, y periodic, z up;
# header id,x,y,z,r,fixed) into an ESyS .geo in ESyS's frame (X' = y periodic, Y' = z up,
# Z' = x run-out), tag 1 = fixed floor, tag 2 = column. ESyS can only make x periodic, hence the
# rotation (a cyclic permutation, so handedness is kept).
# usage: python3 csv2geo.py packing.csv > packing.geo
import sys

rows = []
with open(sys.argv[1]) as f:
    head = f.readline().strip().split(",")
    col = {name: k for k, name in enumerate(head)}
    for line in f:
        v = line.strip().split(",")
        if len(v) < 6:
            continue
        x, y, z, r = (float(v[col[c]]) for c in ("x", "y", "z", "r"))
        tag = 1 if int(float(v[col["fixed"]])) == 1 else 2
        rows.append("%.9e %.9e %.9e %.9e %d %d" % (y, z, x, r, int(v[col["id"]]), tag))
print("LSMGeometry 1.2")
print("BoundingBox 0 -0.005 -0.005 0.01 0.052 0.155")
print("PeriodicBoundaries 1 0 0")
print("Dimension 3D")
print("BeginParticles")
print("Simple")
print(len(rows))
for r in rows:
    print(r)
print("EndParticles")
print("BeginConnect")
print(0)
print("EndConnect")
