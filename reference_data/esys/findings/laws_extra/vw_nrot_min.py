# minimal: does VWFrictionPrms work with NRotSphere? usage: vw_nrot_min.py PTYPE LAW
import sys
from esys.lsm import *
from esys.lsm.util import *
pt = sys.argv[1]; law = sys.argv[2]
sim = LsmMpi(numWorkerProcesses=1, mpiDimList=[1, 1, 1])
sim.initNeighbourSearch(particleType=pt, gridSpacing=4.0e-3, verletDist=2.0e-4)
sim.setSpatialDomain(BoundingBox(Vec3(-0.01, -0.01, -0.01), Vec3(0.01, 0.01, 0.01)))
sim.setTimeStepSize(1e-6)
sim.setNumTimeSteps(10)
P = NRotSphere if pt == "NRotSphere" else RotSphere
sim.createParticle(P(id=0, posn=Vec3(0, 0, 0), radius=1e-3, mass=1.0))
sim.createParticle(P(id=1, posn=Vec3(1.49e-3, 0, 0), radius=0.5e-3, mass=1.0))
print("before create", flush=True)
if law == "VW":
    sim.createInteractionGroup(VWFrictionPrms(name="pp", normalK=3e5, staticMu=0.6, shearK=2.7e5, alpha=1.0))
else:
    sim.createInteractionGroup(NRotFrictionPrms(name="pp", normalK=3e5, dynamicMu=0.6, shearK=2.7e5, scaling=False))
print("after create", flush=True)
sim.setParticleVelocity(1, Vec3(0, 0.01, 0))
sim.createFieldSaver(ParticleVectorFieldSaverPrms(fieldName="force", fileName="pforce", fileFormat="RAW_WITH_ID", beginTimeStep=1, endTimeStep=10, timeStepIncr=1))
sim.run()
print("done", flush=True)
