# A servo-controlled wall, as in the ESyS tutorial's triaxial loader: 48 spheres in a box (floor,
# left and back walls fixed), a top wall that is lowered at constant speed by moveWallBy, and a
# right wall that a Runnable drives with sim.applyForceToWall("rightWall", Vec3(-F, 0, 0)) every
# 5 steps to hold a target normal force F (the wall normal is -x, so the target is along the normal).
# Saves wall Position and Force (RAW_SERIES), a monitor file and particle SUM savers.
# usage: esysparticle wall_servo.py [LAYOUT] [perturb]
#   perturb: move particle 0 by 1e-18 m in x (below the printed precision), to measure how fast such
#   a difference grows in this deck (its chaos floor)
import sys
from esys.lsm import *
from esys.lsm.util import *

layout = sys.argv[1] if len(sys.argv) > 1 else "1"
dims = [int(v) for v in layout.split("x")] if "x" in layout else [int(layout), 1, 1]
perturb = len(sys.argv) > 2 and sys.argv[2] == "perturb"
sim = LsmMpi(numWorkerProcesses=dims[0] * dims[1] * dims[2], mpiDimList=dims)
sim.initNeighbourSearch(particleType="RotSphere", gridSpacing=3.0e-3, verletDist=2.0e-4)
# 6 cells along x: with 2 workers the spheres touching the right wall are not in a ghosted cell
sim.setSpatialDomain(BoundingBox(Vec3(-0.004, -0.004, -0.004), Vec3(0.014, 0.014, 0.008)))
sim.setTimeStepSize(1.0e-6)
N = 5000
sim.setNumTimeSteps(N)

pid = 0
for k in range(3):
    for j in range(4):
        for i in range(4):
            r = 0.92e-3 + 0.02e-3 * ((i * 3 + j * 5 + k * 2) % 4)
            dx = 1.0e-18 if (perturb and pid == 0) else 0.0
            p = RotSphere(pid, Vec3(1.0e-3 + i * 2.0e-3 + dx, 1.0e-3 + j * 2.0e-3, 1.0e-3 + k * 2.0e-3), r, 1.0)
            p.setTag(1)
            sim.createParticle(p)
            pid += 1
sim.setParticleDensity(tag=1, mask=-1, Density=2650.0)
sim.createInteractionGroup(GravityPrms(name="gravity", acceleration=Vec3(0.0, -9.81, 0.0)))
sim.createInteractionGroup(RotFrictionPrms(name="friction", normalK=1.0e4, dynamicMu=0.5, staticMu=0.5, shearK=0.8e4, scaling=False))
walls = [("floor", Vec3(0.0, 0.0, 0.0), Vec3(0.0, 1.0, 0.0)),
         ("top", Vec3(0.0, 8.0e-3, 0.0), Vec3(0.0, -1.0, 0.0)),
         ("left", Vec3(0.0, 0.0, 0.0), Vec3(1.0, 0.0, 0.0)),
         ("right", Vec3(7.99e-3, 0.0, 0.0), Vec3(-1.0, 0.0, 0.0)),
         ("back", Vec3(0.0, 0.0, 0.0), Vec3(0.0, 0.0, 1.0))]
for (name, posn, normal) in walls:
    sim.createWall(name=name, posn=posn, normal=normal)
    sim.createInteractionGroup(NRotElasticWallPrms(name=name + "Wall", wallName=name, normalK=2.0e6))
sim.createInteractionGroup(LocalDampingPrms(name="localDamping", viscosity=0.2))

F_target = 0.02


class Servo(Runnable):
    def __init__(self, sim, every):
        Runnable.__init__(self)
        self.sim = sim
        self.every = every

    def run(self):
        t = self.sim.getTimeStep()
        self.sim.moveWallBy("top", Vec3(0.0, -0.1 * 1.0e-6, 0.0))  # loading wall: 0.1 m/s
        if t % self.every == 0:
            self.sim.applyForceToWall("rightWall", Vec3(-F_target, 0.0, 0.0))


servo = Servo(sim, 5)
sim.addPreTimeStepRunnable(servo)


class Monitor(Runnable):
    def __init__(self, sim, fileName, every):
        Runnable.__init__(self)
        self.sim = sim
        self.every = every
        self.out = open(fileName, "w")
        self.out.write("t right_x right_fx top_y top_fy floor_fy\n")

    def run(self):
        sim = self.sim
        t = sim.getTimeStep()
        if t % self.every == 0:
            self.out.write("%d %.10e %.10e %.10e %.10e %.10e\n" % (
                t, sim.getWallPosition("right")[0], sim.getWallForce("right")[0], sim.getWallPosition("top")[1],
                sim.getWallForce("top")[1], sim.getWallForce("floor")[1]))
        if t == sim.getNumTimeSteps():
            self.out.close()


monitor = Monitor(sim, "monitor.txt", 50)
sim.addPostTimeStepRunnable(monitor)
every = 50
sim.createFieldSaver(WallVectorFieldSaverPrms(wallName=["right", "top", "floor", "left", "back"], fieldName="Force", fileName="wall_force.dat", fileFormat="RAW_SERIES", beginTimeStep=0, endTimeStep=N, timeStepIncr=every))
sim.createFieldSaver(WallVectorFieldSaverPrms(wallName=["right", "top"], fieldName="Position", fileName="wall_pos.dat", fileFormat="RAW_SERIES", beginTimeStep=0, endTimeStep=N, timeStepIncr=every))
sim.createFieldSaver(ParticleScalarFieldSaverPrms(fieldName="e_kin", fileName="ekin.dat", fileFormat="SUM", beginTimeStep=0, endTimeStep=N, timeStepIncr=every))
sim.createFieldSaver(ParticleVectorFieldSaverPrms(fieldName="displacement", fileName="disp_sum.dat", fileFormat="SUM", beginTimeStep=0, endTimeStep=N, timeStepIncr=every))
sim.createFieldSaver(InteractionScalarFieldSaverPrms(interactionName="friction", fieldName="count", fileName="count.dat", fileFormat="SUM", beginTimeStep=0, endTimeStep=N, timeStepIncr=every))
sim.run()
