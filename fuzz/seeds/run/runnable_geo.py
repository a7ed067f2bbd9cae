# Fuzz seed (run): reads tiny.geo, moves a top wall with a Runnable and writes a monitor file with
# % formatting; 300 steps.
from esys.lsm import *
from esys.lsm.util import *


class Mover(Runnable):
    def __init__(self, sim, every):
        Runnable.__init__(self)
        self.sim = sim
        self.every = every
        self.out = open("monitor.csv", "w")

    def run(self):
        t = self.sim.getTimeStep()
        self.sim.moveWallBy("top", Vec3(0.0, -1.0e-7, 0.0))
        if t % self.every == 0:
            ek = 0.0
            for p in self.sim.getParticleList():
                v = p.getVelocity()
                ek += 0.5 * p.getMass() * (v[0] * v[0] + v[1] * v[1] + v[2] * v[2])
            self.out.write("%d,%.6e,%.6e\n" % (t, self.sim.getWallForce("top")[1], ek))
        if t == self.sim.getNumTimeSteps():
            self.out.close()


sim = LsmMpi(numWorkerProcesses=1, mpiDimList=[1, 1, 1])
sim.initNeighbourSearch(particleType="NRotSphere", gridSpacing=2.5e-3, verletDist=2.0e-4)
sim.setTimeStepSize(2.0e-6)
sim.setNumTimeSteps(300)
sim.readGeometry("tiny.geo")
sim.setParticleDensity(tag=1, mask=-1, Density=2650.0)
sim.setParticleDensity(tag=2, mask=-1, Density=2500.0)
sim.createInteractionGroup(NRotFrictionPrms(name="pp", normalK=2.0e4, dynamicMu=0.3, shearK=1.6e4, scaling=False))
sim.createWall(name="top", posn=Vec3(0.0, 0.004, 0.0), normal=Vec3(0.0, -1.0, 0.0))
sim.createInteractionGroup(NRotElasticWallPrms(name="topWall", wallName="top", normalK=1.0e5))
mover = Mover(sim, 50)
sim.addPostTimeStepRunnable(mover)
sim.createFieldSaver(ParticleVectorFieldSaverPrms(fieldName="position", fileName="pos_sum.dat", fileFormat="SUM", beginTimeStep=0, endTimeStep=300, timeStepIncr=50))
sim.run()
