# Fuzz seed (run): the deck language (lists, dicts, comprehensions, string formatting, functions)
# feeding a periodic two-particle run of 200 steps.
import math
from esys.lsm import *
from esys.lsm.util import *


def layout(n, r):
    return [Vec3(i * 2.2 * r, 0.0, 0.0) for i in range(n)]


P = {"r": 1.0e-3, "n": 3, "k": 1.0e4, "steps": 200}
sim = LsmMpi(numWorkerProcesses=1, mpiDimList=[1, 1, 1])
sim.initNeighbourSearch(particleType="NRotSphere", gridSpacing=2.5e-3, verletDist=2.0e-4)
sim.setSpatialDomain(BoundingBox(Vec3(-0.005, -0.005, -0.005), Vec3(0.01, 0.005, 0.005)), circDimList=[True, False, False])
sim.setTimeStepSize(1.0e-6)
sim.setNumTimeSteps(P["steps"])
for i, x in enumerate(layout(P["n"], P["r"])):
    p = NRotSphere(id=i, posn=x, radius=P["r"] * (1.0 - 0.1 * (i % 2)), mass=1.0)
    p.setTag(1 + i % 2)
    sim.createParticle(p)
sim.setParticleDensity(tag=1, mask=-1, Density=2650.0)
sim.setParticleDensity(tag=2, mask=-1, Density=2650.0)
sim.setParticleVelocity(0, Vec3(0.1 * math.cos(0.3), 0.0, 0.0))
sim.createInteractionGroup(NRotElasticPrms(name="pp", normalK=P["k"], scaling=False))
names = ["%s_%d.dat" % (f, P["steps"]) for f in ["ekin", "pos"]]
print("saving %s, r = %.3e, %r" % (", ".join(names), P["r"], sorted(P.keys())))
sim.createFieldSaver(ParticleScalarFieldSaverPrms(fieldName="e_kin", fileName=names[0], fileFormat="SUM", beginTimeStep=0, endTimeStep=P["steps"], timeStepIncr=10))
sim.createFieldSaver(ParticleVectorFieldSaverPrms(fieldName="position", fileName=names[1], fileFormat="RAW_SERIES", beginTimeStep=0, endTimeStep=P["steps"], timeStepIncr=20))
sim.run()
