# The order in which getParticleList returns the particles (ESyS: its storage order, by grid cell
# with z most significant, then y, then x, insertion order inside a cell, worker by worker),
# printed from a Runnable every 250 steps while particles fall and mix; also visitParticlesWithId.
# usage: esysparticle particle_order.py [LAYOUT]
import sys
from esys.lsm import *
from esys.lsm.util import *

layout = sys.argv[1] if len(sys.argv) > 1 else "1"
dims = [int(v) for v in layout.split("x")] if "x" in layout else [int(layout), 1, 1]
sim = LsmMpi(numWorkerProcesses=dims[0] * dims[1] * dims[2], mpiDimList=dims)
sim.initNeighbourSearch(particleType="RotSphere", gridSpacing=2.5e-3, verletDist=2.0e-4)
sim.setSpatialDomain(BoundingBox(Vec3(-0.002, -0.002, -0.002), Vec3(0.016, 0.016, 0.010)))
sim.setTimeStepSize(1.0e-5)
N = 3000
sim.setNumTimeSteps(N)
pid = 0
for k in range(3):
    for j in range(4):
        for i in range(5):
            r = 0.8e-3 + 0.05e-3 * ((i * 3 + j * 5 + k * 7) % 4)
            # ids not in position order: the order of the list must come from the cells
            p = RotSphere(id=(pid * 7) % 60, posn=Vec3(1.0e-3 + i * 2.6e-3 + 0.2e-3 * (j % 2), 1.0e-3 + j * 2.4e-3, 1.0e-3 + k * 2.6e-3), radius=r, mass=1.0)
            p.setLinearVelocity(Vec3(0.05 * ((pid % 3) - 1), -0.1, 0.03 * ((pid % 5) - 2)))
            sim.createParticle(p)
            pid += 1
sim.setParticleDensity(tag=-1, mask=-1, Density=2600.0)
sim.createInteractionGroup(GravityPrms(name="gravity", acceleration=Vec3(0.0, -9.81, 0.0)))
sim.createInteractionGroup(RotFrictionPrms(name="friction", normalK=1.0e3, dynamicMu=0.4, staticMu=0.4, shearK=0.8e3, scaling=False))
sim.createWall(name="floor", posn=Vec3(0.0, 0.0, 0.0), normal=Vec3(0.0, 1.0, 0.0))
sim.createInteractionGroup(NRotElasticWallPrms(name="floorWall", wallName="floor", normalK=1.0e6))


class Ids:
    def __init__(self):
        self.seen = []

    def visitRotSphere(self, p):
        self.seen.append(p.getId())


class Order(Runnable):
    def __init__(self, sim):
        Runnable.__init__(self)
        self.sim = sim
        self.out = open("order.txt", "w")

    def run(self):
        t = self.sim.getTimeStep()
        if t % 250 == 0 or t == 1:
            ids = [p.getId() for p in self.sim.getParticleList()]
            v = Ids()
            self.sim.visitParticlesWithId([], v)
            self.out.write("%d %s | %s\n" % (t, " ".join(str(i) for i in ids), " ".join(str(i) for i in v.seen)))
        if t == N:
            self.out.close()


order = Order(sim)
sim.addPostTimeStepRunnable(order)
sim.run()
