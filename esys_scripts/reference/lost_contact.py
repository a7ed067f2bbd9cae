# A contact with a particle that left the domain goes on (measured in ESyS:
# reference_data/esys/findings/lost_contacts/). A (id 0) and B (id 1, tag 2) touch and move
# together along +z at 1 m/s; A's centre passes the domain face z = 20 first and A leaves the
# neighbour table at the rebuild of step 148, while the two still overlap; a linear damping group
# (of negligible viscosity) keeps ESyS moving the particle that left. ESyS goes on pushing B
# with A's contact until the two part: B's velocity is saved every step.
# usage: esysparticle lost_contact.py [NWORKERS]
import sys
from esys.lsm import *
from esys.lsm.util import *

nw = int(sys.argv[1]) if len(sys.argv) > 1 else 1
sim = LsmMpi(numWorkerProcesses=nw, mpiDimList=[nw, 1, 1])
sim.initNeighbourSearch(particleType="NRotSphere", gridSpacing=2.5, verletDist=0.1)
sim.setSpatialDomain(BoundingBox(Vec3(-20, -20, -20), Vec3(20, 20, 20)))
sim.setTimeStepSize(1e-3)
sim.setNumTimeSteps(900)
a = NRotSphere(id=0, posn=Vec3(0, 0, 19.85), radius=0.2, mass=1.0)
a.setLinearVelocity(Vec3(0, 0, 1.0))
b = NRotSphere(id=1, posn=Vec3(0, 0, 19.5), radius=0.2, mass=1.0)
b.setLinearVelocity(Vec3(0, 0, 1.0))
b.setTag(2)
sim.createParticle(a)
sim.createParticle(b)
sim.createInteractionGroup(NRotElasticPrms(name="e", normalK=10.0, scaling=False))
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
