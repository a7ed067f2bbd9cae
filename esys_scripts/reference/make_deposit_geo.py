# Writes deposit.geo: 324 spheres (r in [0.5, 1] mm) on a jittered 9 x 4 x 9 lattice above a floor,
# inside a 20 mm x 20 mm box. Deterministic (a fixed linear congruential generator), so re-running
# it gives the same file. usage: python3 make_deposit_geo.py > deposit.geo
state = [12345]
def rnd():
    state[0] = (1103515245 * state[0] + 12345) % 2147483648
    return state[0] / 2147483648.0

rows = []
pid = 0
for j in range(4):
    for i in range(9):
        for k in range(9):
            r = 0.5e-3 + 0.5e-3 * rnd()
            x = 1.1e-3 + i * 2.2e-3 + (rnd() - 0.5) * 0.1e-3
            y = 1.2e-3 + j * 2.2e-3 + (rnd() - 0.5) * 0.1e-3
            z = 1.1e-3 + k * 2.2e-3 + (rnd() - 0.5) * 0.1e-3
            rows.append("%.9e %.9e %.9e %.9e %d %d" % (x, y, z, r, pid, 1 + j % 2))
            pid += 1
print("LSMGeometry 1.2")
print("BoundingBox 0 -0.002 0 0.02 0.03 0.02")
print("PeriodicBoundaries 0 0 0")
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
