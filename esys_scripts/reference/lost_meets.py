# A particle that left the domain still meets new partners in ESyS (probe, 2026-12-25): A (id 0)
# leaves through z = 20 at 0.5 m/s (its centre passes the face at step 100, it leaves the listing
# at the next rebuild), B (id 1, tag 2) follows at 1.5 m/s and reaches A at about step 250,
# after A left. ESyS: B bounces off A (its v_z falls from 1.5 to 0.5, an elastic collision of
# equal masses); esys-rs (lost pairs only for contacts that touch when a particle leaves): B
# flies on at 1.5.
# usage: esysparticle lost_meets.py [NWORKERS]
import sys
from esys.lsm import *
from esys.lsm.util import *

nw = int(sys.argv[1]) if len(sys.argv) > 1 else 1
sim = LsmMpi(numWorkerProcesses=nw, mpiDimList=[nw, 1, 1])
sim.initNeighbourSearch(particleType="NRotSphere", gridSpacing=2.5, verletDist=0.1)
sim.setSpatialDomain(BoundingBox(Vec3(-20, -20, -20), Vec3(20, 20, 20)))
sim.setTimeStepSize(1e-3)
sim.setNumTimeSteps(900)
a = NRotSphere(id=0, posn=Vec3(0, 0, 19.95), radius=0.2, mass=1.0)
a.setLinearVelocity(Vec3(0, 0, 0.5))
b = NRotSphere(id=1, posn=Vec3(0, 0, 19.3), radius=0.2, mass=1.0)
b.setLinearVelocity(Vec3(0, 0, 1.5))
b.setTag(2)
sim.createParticle(a)
sim.createParticle(b)
sim.createInteractionGroup(NRotElasticPrms(name="e", normalK=1000.0, scaling=False))
sim.createInteractionGroup(LinDampingPrms(name="d", viscosity=1e-9, maxIterations=10))
sim.createFieldSaver(
    TaggedParticleVectorFieldSaverPrms(
        fieldName="velocity", fileName="vb.dat", fileFormat="RAW_SERIES",
        beginTimeStep=0, endTimeStep=900, timeStepIncr=1, tag=2, mask=-1))
sim.createFieldSaver(
    TaggedParticleVectorFieldSaverPrms(
        fieldName="position", fileName="xb.dat", fileFormat="RAW_SERIES",
        beginTimeStep=0, endTimeStep=900, timeStepIncr=1, tag=2, mask=-1))
sim.run()
