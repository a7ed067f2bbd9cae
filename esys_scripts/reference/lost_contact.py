# Particles that left the domain go on interacting in ESyS (measured:
# reference_data/esys/findings/lost_contacts/). Two particles move along +z towards the domain
# face z = 20 (cells of 2.5); a linear damping group (of negligible viscosity) keeps ESyS moving
# the particle that left. B's velocity and position are saved every step.
# - default: A (id 0) and B (id 1, tag 2) touch and move together at 1 m/s; A leaves the
#   listing at the rebuild of step 148 while the two still overlap, and goes on pushing B.
# - meets: A leaves at 0.5 m/s (unlisted after step 100), B follows at 1.5 m/s and reaches A at
#   about step 250, after A left: B bounces off A (v_z 1.5 -> 0.5, equal masses).
# usage: esysparticle lost_contact.py [meets] [NWORKERS]
import sys
from esys.lsm import *
from esys.lsm.util import *

args = sys.argv[1:]
meets = "meets" in args
args = [a for a in args if a != "meets"]
nw = int(args[0]) if args else 1
sim = LsmMpi(numWorkerProcesses=nw, mpiDimList=[nw, 1, 1])
sim.initNeighbourSearch(particleType="NRotSphere", gridSpacing=2.5, verletDist=0.1)
sim.setSpatialDomain(BoundingBox(Vec3(-20, -20, -20), Vec3(20, 20, 20)))
sim.setTimeStepSize(1e-3)
sim.setNumTimeSteps(900)
# (z, v_z) of A and B, and the contact stiffness
(za, va), (zb, vb), k = ((19.95, 0.5), (19.3, 1.5), 1000.0) if meets else ((19.85, 1.0), (19.5, 1.0), 10.0)
a = NRotSphere(id=0, posn=Vec3(0, 0, za), radius=0.2, mass=1.0)
a.setLinearVelocity(Vec3(0, 0, va))
b = NRotSphere(id=1, posn=Vec3(0, 0, zb), radius=0.2, mass=1.0)
b.setLinearVelocity(Vec3(0, 0, vb))
b.setTag(2)
sim.createParticle(a)
sim.createParticle(b)
sim.createInteractionGroup(NRotElasticPrms(name="e", normalK=k, scaling=False))
sim.createInteractionGroup(LinDampingPrms(name="d", viscosity=1e-9, maxIterations=10))
for field, name in [("velocity", "vb.dat"), ("position", "xb.dat")]:
    sim.createFieldSaver(
        TaggedParticleVectorFieldSaverPrms(
            fieldName=field, fileName=name, fileFormat="RAW_SERIES",
            beginTimeStep=0, endTimeStep=900, timeStepIncr=1, tag=2, mask=-1))
sim.run()
