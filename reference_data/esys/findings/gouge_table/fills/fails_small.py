# Standalone RandomBoxPacker with a small maxInsertFails (3): the fill's end rule
# (does an insertion on the last allowed trial end the fill?) shows in the counts.
from esys.lsm.util import Vec3, BoundingBox, seedDefaultRng
from esys.lsm import geometry as g
for seed in range(1, 21):
    seedDefaultRng(seed)
    p = g.RandomBoxPacker(0.2, 0.5, 0.5, 3, BoundingBox(Vec3(0, 0, 0), Vec3(3, 3, 3)))
    p.generate()
    print("seed %d n %d" % (seed, p.getNumSpheres()))
