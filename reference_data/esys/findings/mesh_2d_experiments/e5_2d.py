# e5: 2D mode probes (force2dComputations(True)), m and forces after one step (dt=1 unless noted)
import sys
from esys.lsm import *
from esys.lsm.util import *
sim = LsmMpi(numWorkerProcesses=1, mpiDimList=[1, 1, 1])
sim.initNeighbourSearch(particleType="RotSphere", gridSpacing=2.5, verletDist=0.1)
sim.setSpatialDomain(BoundingBox(Vec3(-10, -10, -10), Vec3(10, 10, 10)))
sim.force2dComputations(True)
sim.setTimeStepSize(1.0)
sim.setNumTimeSteps(1)
ps = [(0, (0.0, 5.0, 0.0), 0.5), (1, (0.9, 5.0, 0.3), 0.7),   # pair, overlapping, z offset
      (2, (1.0, 0.4, 0.0), 0.5),                               # on the line mesh (y=0, x in -3..3), d=0.4
      (3, (-5.0, -3.0, 0.0), 0.8),                             # on the wall y=-3.5, d=0.5
      (4, (-5.0, 5.0, 0.0), 0.6)]                              # free (mass check)
for i, x, r in ps:
    p = RotSphere(id=i, posn=Vec3(*x), radius=r, mass=1.0); p.setTag(1 if i < 4 else 2); sim.createParticle(p)
sim.setParticleDensity(tag=2, mask=-1, Density=3.0)
sim.createInteractionGroup(NRotElasticPrms(name="pair", normalK=100.0, scaling=True))
sim.createWall(name="w", posn=Vec3(0, -3.5, 0), normal=Vec3(0, 1, 0))
sim.createInteractionGroup(NRotElasticWallPrms(name="wl", wallName="w", normalK=100.0))
try:
    sim.readMesh2D(fileName=sys.argv[1] if len(sys.argv) > 1 else "line1.msh", meshName="line", tag=0)
    sim.createInteractionGroup(NRotElasticLinMeshPrms(name="lm", meshName="line", normalK=100.0))
except Exception as e:
    print("EXC", type(e).__name__, e)
class P(Runnable):
    def __init__(s): Runnable.__init__(s)
    def run(s):
        for q in sorted(sim.getParticleList(), key=lambda q: q.getId()):
            print("id", q.getId(), "v", repr(tuple(q.getVelocity())), "m", repr(q.getMass()), "w", repr(tuple(q.getAngularVelocity())))
pr = P(); sim.addPostTimeStepRunnable(pr)
sim.run()
