# GrainRandomBoxPacker with grain generators written in the deck (RndGrainGen subclasses), run
# unchanged by real ESyS (Debian's /usr/bin/python3, no MPI) and by esys-rs; tests/grains.rs
# compares esys-rs's output with ESyS's, stored in reference_data/esys/geometry/grains.txt:
#   /usr/bin/python3 esys_scripts/reference/grain_packing.py > reference_data/esys/geometry/grains.txt
#   /usr/bin/python3 esys_scripts/reference/grain_packing.py seeds > reference_data/esys/geometry/grains_seeds.txt
# The deck keeps every grain it returns alive (ESyS crashes reading a grain Python has freed).
import sys
from esys.lsm.util import Vec3, BoundingBox, seedDefaultRng
from esys.lsm.geometry import RndGrainGen, Grain, SimpleSphere, GrainRandomBoxPacker

kept = []


class Grains(RndGrainGen):
    """Grains of `shape` made inside the sphere the packer fits."""

    def __init__(self, minR, maxR, shape):
        RndGrainGen.__init__(self, minR, maxR, minR / 2, maxR)
        self.shape = shape
        self.calls = 0

    def getGrain(self, p):
        self.calls += 1
        g = Grain(77)
        c, r = p.getCentre(), p.getRadius()
        if self.shape == "single":
            g.createParticle(SimpleSphere(c, r, p.getId(), p.getTag()))
        elif self.shape == "pair":
            g.createParticle(SimpleSphere(c - Vec3(r / 2, 0, 0), r / 2, 5, 9))
            g.createParticle(SimpleSphere(c + Vec3(r / 2, 0, 0), r / 2, 5, 3, 7.0))
        elif self.shape == "gaps" and self.calls % 3 != 0:
            g.createParticle(SimpleSphere(c + Vec3(0, 0, -r / 2), r / 2, 1, 4))
        kept.append(g)
        return g


CASES = [
    ("single", 0.2, 0.5, 0.5, 1000, 4.0, 1),
    ("pair", 0.2, 0.5, 0.5, 1000, 4.0, 1),
    ("pair", 0.2, 0.5, 0.5, 50, 3.0, 2),
    ("gaps", 0.2, 0.5, 0.5, 50, 3.0, 3),
]
# `grain_packing.py seeds`: the two-particle grains over seeds 1-20 (grains_seeds.txt), where
# the lists part from ESyS's at round-off-decided fits and are compared as a whole
if sys.argv[1:] == ["seeds"]:
    CASES = [("pair", 0.2, 0.5, 0.5, 50, 3.0, seed) for seed in range(1, 21)]

for shape, minR, maxR, cpr, fails, size, seed in CASES:
    gen = Grains(minR, maxR, shape)
    print("case %s seed %d: radii %r %r %r %r" % (shape, seed, gen.getMinGrainRadius(),
          gen.getMaxGrainRadius(), gen.getMinParticleRadius(), gen.getMaxParticleRadius()))
    seedDefaultRng(seed)
    packer = GrainRandomBoxPacker(gen, cpr, fails, BoundingBox(Vec3(0, 0, 0), Vec3(size, size, size)))
    packer.generate()
    print("grains %d spheres %d calls %d" % (packer.getNumGrains(), packer.getNumSpheres(), gen.calls))
    grains = packer.getGrainCollection()  # kept: ESyS crashes iterating a temporary one
    for g in grains:
        for s in g:
            q = s.getPosn()
            print("%d %d %d %r %r %r %r %r" % (g.getId(), s.getId(), s.getTag(), q[0], q[1], q[2],
                                               s.getRadius(), s.getMass()))
        if g.getNumParticles() == 0:
            print("%d empty" % g.getId())
