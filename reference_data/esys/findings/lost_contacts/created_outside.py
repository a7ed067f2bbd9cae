# Particles created outside the domain (probe, 2026-12-25): domain -1..1 in cells of 0.5; ids 0-3
# at x = 0, 1.2 (in the cell beyond the face), 1.8 and 5 (beyond it), all moving at -1 m/s.
# ESyS: getNumParticles() is 1 right after the creations (only id 0 listed); id 1 is listed
# from step 226 (it crossed x = 1 at step 200); ids 2 and 3 never appear. esys-rs refuses the
# createParticle (bad input 15) instead: not changed yet.
import sys
from esys.lsm import *
from esys.lsm.util import *
sim = LsmMpi(numWorkerProcesses=1, mpiDimList=[1, 1, 1])
sim.initNeighbourSearch(particleType="NRotSphere", gridSpacing=0.5, verletDist=0.05)
sim.setSpatialDomain(BoundingBox(Vec3(-1, -1, -1), Vec3(1, 1, 1)))
sim.setTimeStepSize(1e-3)
sim.setNumTimeSteps(300)
for i, x in enumerate([0.0, 1.2, 1.8, 5.0]):
    p = NRotSphere(id=i, posn=Vec3(x, 0, 0), radius=0.05, mass=1.0)
    p.setLinearVelocity(Vec3(-1.0, 0, 0))
    sim.createParticle(p)
print("after create", sim.getNumParticles())
class Count(Runnable):
    def __init__(self):
        Runnable.__init__(self)
        self.last = -1
    def run(self):
        n = sim.getNumParticles()
        if n != self.last:
            print("step %d count %d ids %s" % (sim.getTimeStep(), n, sorted(p.getId() for p in sim.getParticleList())))
            self.last = n
c = Count()
sim.addPostTimeStepRunnable(c)
sim.run()
