# Variant of deck_packed.py: argv = x1 y1 z1 padR bMin bMax gMin gMax bSize gSize fails ; prints getters, builds GougeConfig
import sys
from esys.lsm.util import Vec3, BoundingBox, seedDefaultRng
from esys.lsm.geometry import (RndGrainGen, Grain, SimpleSphere, GougeConfig, GougeConfigPrms,
                               ParticleRndPackPrms, GrainRndPackPrms)
import os
X0 = float(os.environ.get("X0", "0"))
a = [float(v) for v in sys.argv[1:12]]
x1, y1, z1, padR, bMin, bMax, gMin, gMax, bSize, gSize, fails = a
class OneParticle(RndGrainGen):
    def __init__(self, minR, maxR):
        RndGrainGen.__init__(self, minR, maxR, minR, maxR)
    def getGrain(self, p):
        g = Grain(); g.createParticle(SimpleSphere(p.getCentre(), p.getRadius(), p.getId(), p.getTag())); return g
gen = OneParticle(gMin, gMax)
seedDefaultRng(5489)
prms = GougeConfigPrms(BoundingBox(Vec3(X0, 0, 0), Vec3(x1, y1, z1)), padR, ParticleRndPackPrms(bSize, bMin, bMax),
                       GrainRndPackPrms(gSize, gen, 5), int(fails), [False, False, False], 0.001, 0.01, 3)
print("PRMS minR %r maxR %r" % (prms.getMinParticleRadius(), prms.getMaxParticleRadius()), flush=True)
gc = GougeConfig(prms)
print("DOM", gc.getDomainBBox(), flush=True)
