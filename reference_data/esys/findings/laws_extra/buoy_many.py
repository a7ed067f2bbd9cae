# Buoyancy volume probe: 80 frozen unit-mass RotSpheres with radii 0.3-1.5 mm at pseudo-random heights
# straddling the surface; BuoyancyPrms(acceleration=(0,-G,0), fluidDensity=RHO, fluidHeight=H): with
# G = RHO = 1 the printed acceleration (= F*(1/m), m = 1) is the submerged volume itself.
# usage: esysparticle buoy_many.py G RHO H
import sys
from esys.lsm import *
from esys.lsm.util import *
G, RHO, H = [float(v) for v in sys.argv[1:4]]
sim = LsmMpi(numWorkerProcesses=1, mpiDimList=[1, 1, 1])
sim.initNeighbourSearch(particleType="RotSphere", gridSpacing=4.0e-3, verletDist=2.0e-4)
sim.setSpatialDomain(BoundingBox(Vec3(-0.2, -0.05, -0.05), Vec3(0.2, 0.05, 0.05)))
sim.setTimeStepSize(1.0e-6)
sim.setNumTimeSteps(1)
seed = 12345
def rnd():
    global seed
    seed = (seed * 1103515245 + 12345) % 2147483648
    return seed / 2147483648.0
out = open("input.txt", "w")
for i in range(80):
    r = 0.3e-3 + 1.2e-3 * rnd()
    y = H + (2.2 * rnd() - 1.1) * r
    q = RotSphere(id=i, posn=Vec3(i * 4.0e-3 - 0.16, y, 0.0), radius=r, mass=1.0)
    out.write("%d %r %r\n" % (i, y, r))
    sim.createParticle(q)
out.close()
sim.setParticleNonDynamic(0)
sim.createInteractionGroup(BuoyancyPrms(name="buoy", acceleration=Vec3(0.0, -G, 0.0), fluidDensity=RHO, fluidHeight=H))

class Probe(Runnable):
    def __init__(self):
        Runnable.__init__(self)
    def run(self):
        with open("state.txt", "w") as f:
            for p in sorted(sim.getParticleList(), key=lambda q: q.getId()):
                a = p.getLinearAcceleration()
                f.write("%d %r %r %r %r %r\n" % (p.getId(), p.getPosn()[1], p.getRad(), a[0], a[1], a[2]))
pr = Probe()
sim.addPostTimeStepRunnable(pr)
sim.run()
