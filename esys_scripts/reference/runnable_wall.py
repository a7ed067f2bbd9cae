# A deck with Runnables: a pre-time-step WallMover (from the helper module WallMover.py beside
# this deck) pushes a top wall down onto 27 spheres resting on a floor; a post-time-step Runnable
# of the deck itself writes a monitor file with open().write and % formatting.
# usage: esysparticle runnable_wall.py [LAYOUT]
import sys
from esys.lsm import *
from esys.lsm.util import *
from WallMover import WallMover

layout = sys.argv[1] if len(sys.argv) > 1 else "1"
# worker layout: N (N workers along x) or AxBxC; esys-rs runs any layout as one process
dims = [int(v) for v in layout.split("x")] if "x" in layout else [int(layout), 1, 1]
sim = LsmMpi(numWorkerProcesses=dims[0] * dims[1] * dims[2], mpiDimList=dims)
sim.initNeighbourSearch(particleType="RotSphere", gridSpacing=3.0e-3, verletDist=2.0e-4)
sim.setSpatialDomain(BoundingBox(Vec3(-0.002, -0.002, -0.002), Vec3(0.008, 0.010, 0.008)))
sim.setTimeStepSize(1.0e-6)
N = 8000
sim.setNumTimeSteps(N)

pid = 0
for i in range(3):
    for j in range(3):
        for k in range(3):
            r = 0.9e-3 + 0.05e-3 * ((i + j + k) % 3)
            p = RotSphere(id=pid, posn=Vec3(1.0e-3 + i * 2.0e-3, 1.0e-3 + j * 2.0e-3, 1.0e-3 + k * 2.0e-3), radius=r, mass=1.0)
            p.setTag(1)
            sim.createParticle(p)
            pid += 1
sim.setParticleDensity(tag=1, mask=-1, Density=2650.0)
sim.createInteractionGroup(GravityPrms(name="gravity", acceleration=Vec3(0.0, -9.81, 0.0)))
sim.createInteractionGroup(RotFrictionPrms(name="friction", normalK=1.0e4, dynamicMu=0.5, staticMu=0.5, shearK=0.8e4, scaling=False))
sim.createWall(name="floor", posn=Vec3(0.0, 0.0, 0.0), normal=Vec3(0.0, 1.0, 0.0))
sim.createWall(name="top", posn=Vec3(0.0, 6.1e-3, 0.0), normal=Vec3(0.0, -1.0, 0.0))
sim.createInteractionGroup(NRotElasticWallPrms(name="floorWall", wallName="floor", normalK=5.0e6))
sim.createInteractionGroup(NRotElasticWallPrms(name="topWall", wallName="top", normalK=5.0e6))
sim.createInteractionGroup(LocalDampingPrms(name="localDamping", viscosity=0.1))

mover = WallMover(sim, "top", Vec3(0.0, -0.05, 0.0), startTime=500)
sim.addPreTimeStepRunnable(mover)


class Monitor(Runnable):
    def __init__(self, sim, fileName, every):
        Runnable.__init__(self)
        self.sim = sim
        self.every = every
        self.out = open(fileName, "w")
        self.out.write("t,top_y,top_fy,floor_fy,ekin,max_y\n")

    def run(self):
        t = self.sim.getTimeStep()
        if t % self.every == 0:
            ek = 0.0
            ymax = -1.0
            for p in self.sim.getParticleList():
                v = p.getVelocity()
                ek += 0.5 * p.getMass() * (v[0] * v[0] + v[1] * v[1] + v[2] * v[2])
                top = p.getPosn()[1] + p.getRad()
                if top > ymax:
                    ymax = top
            fy = self.sim.getWallForce("top")[1]
            self.out.write("%d,%.6e,%.6e,%.6e,%.6e,%.6e\n" % (t, self.sim.getWallPosition("top")[1], fy, self.sim.getWallForce("floor")[1], ek, ymax))
        if t == self.sim.getNumTimeSteps():
            self.out.close()


monitor = Monitor(sim, "monitor.csv", 200)
sim.addPostTimeStepRunnable(monitor)
sim.createFieldSaver(WallVectorFieldSaverPrms(wallName=["top", "floor"], fieldName="Force", fileName="wall_force.dat", fileFormat="RAW_SERIES", beginTimeStep=0, endTimeStep=N, timeStepIncr=200))
sim.createFieldSaver(WallVectorFieldSaverPrms(wallName="top", fieldName="Position", fileName="wall_pos.dat", fileFormat="RAW_SERIES", beginTimeStep=0, endTimeStep=N, timeStepIncr=200))
sim.createFieldSaver(ParticleScalarFieldSaverPrms(fieldName="e_kin", fileName="ekin.dat", fileFormat="SUM", beginTimeStep=0, endTimeStep=N, timeStepIncr=200))
sim.createFieldSaver(InteractionVectorFieldSaverPrms(interactionName="friction", fieldName="force", fileName="iforce_sum.dat", fileFormat="SUM", beginTimeStep=0, endTimeStep=N, timeStepIncr=200))
sim.run()
