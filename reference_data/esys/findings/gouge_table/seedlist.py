# GougeConfig's random fill over eight seeds (the "packed" case of gouge_config.py): per seed the
# pad, block and gouge counts, the blocks' and the gouge's sphere volume and the connection count.
# Run unchanged by real ESyS (Debian's /usr/bin/python3, no MPI) and by esys-rs; tests/gouge.rs
# compares the statistics with ESyS's, stored in reference_data/esys/geometry/gouge_stats.txt:
#   /usr/bin/python3 esys_scripts/reference/gouge_stats.py > reference_data/esys/geometry/gouge_stats.txt
from esys.lsm.util import Vec3, BoundingBox, seedDefaultRng
from esys.lsm.geometry import (RndGrainGen, Grain, SimpleSphere, GougeConfig, GougeConfigPrms,
                               ParticleRndPackPrms, GrainRndPackPrms)
kept = []
class OneParticle(RndGrainGen):
    def __init__(self, minR, maxR):
        RndGrainGen.__init__(self, minR, maxR, minR, maxR)
    def getGrain(self, p):
        g = Grain()
        g.createParticle(SimpleSphere(p.getCentre(), p.getRadius(), p.getId(), p.getTag()))
        kept.append(g)
        return g
import sys
for seed in [int(a) for a in sys.argv[1:]] or range(1, 9):
    seedDefaultRng(seed)
    gen = OneParticle(0.3, 0.6)
    bp = ParticleRndPackPrms(2.0, 0.2, 0.4)
    gp = GrainRndPackPrms(3.0, gen, 5)
    prms = GougeConfigPrms(BoundingBox(Vec3(0, 0, 0), Vec3(6, 10, 4)), 0.5, bp, gp, 50)
    gc = GougeConfig(prms)
    gc.generate()
    gc.tagRndBlockParticles(1)
    gc.tagGougeParticles(2)
    pc = gc.getParticleCollection()
    n = [0, 0, 0]
    v = [0.0, 0.0, 0.0]
    for s in pc:
        t = s.getTag()
        n[t] += 1
        v[t] += 4.0 / 3.0 * 3.141592653589793 * s.getRadius() ** 3
    for s in pc:
        q = s.getPosn()
        print("p %d %d %r %r %r %r" % (s.getId(), s.getTag(), q[0], q[1], q[2], s.getRadius()))
    print("seed %d pads %d blocks %d gouge %d vol_blocks %.4f vol_gouge %.4f conns %d" % (seed, n[0], n[1], n[2], v[1], v[2], len(gc.getConnectionList())))
