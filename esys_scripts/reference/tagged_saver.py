# Tagged interaction scalar savers: a row of eight spheres with tags 1, 2, 3, 5 driven together
# and apart, so contacts form and break, saved with TaggedInteractionScalarFieldSaverPrms for
# several (tag, mask) choices in SUM, RAW, RAW2 and RAW_WITH_ID. (Measured in ESyS: a pair
# counts when either particle's tag matches; SUM and RAW keep only those, RAW2 and RAW_WITH_ID
# write every pair; MAX crashes ESyS.) Also ESyS's elastic quirk: a parted pair's saved force
# and energy stay those of its last contact until the pair leaves the neighbour list. The run
# stops at step 1000: at step 1050 every pair but the two end ones has parted, and ESyS then
# stores the interactions in an order esys-rs does not reproduce yet (findings/laws_stale.md).
# usage: esysparticle tagged_saver.py [NWORKERS]
import sys
from esys.lsm import *
from esys.lsm.util import *

nw = int(sys.argv[1]) if len(sys.argv) > 1 else 1
sim = LsmMpi(numWorkerProcesses=nw, mpiDimList=[nw, 1, 1])
sim.initNeighbourSearch(particleType="NRotSphere", gridSpacing=2.5, verletDist=0.2)
sim.setSpatialDomain(BoundingBox(Vec3(-10, -10, -10), Vec3(10, 10, 10)))
sim.setTimeStepSize(1.0e-3)
sim.setNumTimeSteps(1000)
tags = [1, 2, 1, 3, 5, 2, 3, 1]
for i in range(8):
    p = NRotSphere(id=i, posn=Vec3(-7.7 + 2.1 * i, 0.05 * (i % 3), 0.0), radius=1.0, mass=1.0)
    p.setTag(tags[i])
    p.setLinearVelocity(Vec3(0.4 * (3.5 - i), 0.0, 0.0))
    sim.createParticle(p)
sim.createInteractionGroup(NRotElasticPrms(name="spring", normalK=100.0, scaling=False))
for (t, m, name) in [(1, -1, "t1"), (2, -1, "t2"), (1, 1, "odd"), (4, 4, "bit4"), (7, -1, "none")]:
    for fmt in ["SUM", "RAW", "RAW2", "RAW_WITH_ID"]:
        sim.createFieldSaver(TaggedInteractionScalarFieldSaverPrms(
            interactionName="spring", fieldName="potential_energy", fileName="%s_%s" % (name, fmt),
            fileFormat=fmt, beginTimeStep=0, endTimeStep=1000, timeStepIncr=50, tag=t, mask=m))
sim.createFieldSaver(InteractionScalarFieldSaverPrms(
    interactionName="spring", fieldName="potential_energy", fileName="all_SUM",
    fileFormat="SUM", beginTimeStep=0, endTimeStep=1000, timeStepIncr=50))
sim.createFieldSaver(ParticleVectorFieldSaverPrms(
    fieldName="position", fileName="positions", fileFormat="RAW_SERIES",
    beginTimeStep=0, endTimeStep=1000, timeStepIncr=50))
sim.run()
