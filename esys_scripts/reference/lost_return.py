# Particles that leave the domain stay in ESyS's neighbour table, unlisted, while they are within
# one grid cell of it (measured: reference_data/esys/findings/lost_contacts/). Two particles are
# thrown up through z = 20 of a -20..20 domain (cells of 2.5) under gravity: A to an apex of
# 22.4 (within the cell beyond the face: it comes back and is listed again), C to 22.6 (beyond:
# deleted); B rests on a floor wall. A Runnable
# writes the particle count whenever it changes, and a saver A's and C's positions while listed.
# With "undamped", no damping group: ESyS moves the particles that left all the same.
# usage: esysparticle lost_return.py [undamped] [NWORKERS]
import sys, math
from esys.lsm import *
from esys.lsm.util import *

args = sys.argv[1:]
undamped = "undamped" in args
args = [a for a in args if a != "undamped"]
nw = int(args[0]) if args else 1
sim = LsmMpi(numWorkerProcesses=nw, mpiDimList=[nw, 1, 1])
sim.initNeighbourSearch(particleType="NRotSphere", gridSpacing=2.5, verletDist=0.1)
sim.setSpatialDomain(BoundingBox(Vec3(-20, -20, -20), Vec3(20, 20, 20)))
sim.setTimeStepSize(1e-3)
sim.setNumTimeSteps(2000)
g = 10.0
for pid, x, apex in [(0, -5.0, 22.4), (2, 5.0, 22.6)]:
    p = NRotSphere(id=pid, posn=Vec3(x, 0, 19.5), radius=0.2, mass=1.0)
    p.setLinearVelocity(Vec3(0, 0, math.sqrt(2 * g * (apex - 19.5))))
    p.setTag(3)
    sim.createParticle(p)
sim.createParticle(NRotSphere(id=1, posn=Vec3(0, 0, -19.0), radius=0.2, mass=1.0))
sim.createInteractionGroup(GravityPrms(name="g", acceleration=Vec3(0, 0, -g)))
sim.createInteractionGroup(NRotElasticPrms(name="e", normalK=10.0, scaling=False))
sim.createWall(name="floor", posn=Vec3(0, 0, -19.5), normal=Vec3(0, 0, 1))
sim.createInteractionGroup(NRotElasticWallPrms(name="fw", wallName="floor", normalK=1000.0))
if not undamped:
    sim.createInteractionGroup(LinDampingPrms(name="d", viscosity=1e-9, maxIterations=10))
sim.createFieldSaver(
    TaggedParticleVectorFieldSaverPrms(
        fieldName="position", fileName="thrown.dat", fileFormat="RAW_SERIES",
        beginTimeStep=0, endTimeStep=2000, timeStepIncr=1, tag=3, mask=-1))


class Count(Runnable):
    def __init__(self):
        Runnable.__init__(self)
        self.last = -1
        self.out = open("count.txt", "w")

    def run(self):
        n = sim.getNumParticles()
        if n != self.last:
            self.out.write("%d %d\n" % (sim.getTimeStep(), n))
            self.out.flush()
            self.last = n


counter = Count()
sim.addPostTimeStepRunnable(counter)
sim.run()
