# applyForceToWall on a bonded wall: three spheres of different radii tied to a wall
# (NRotBondedWallPrms) while a pre-time-step Runnable servoes the wall with a constant force every
# step (measured: the wall moves by the force over the sum of the bonds' stiffnesses,
# k = pi R normalK, against the particles' displacements). The tutorial's shear cell loads its
# driving walls this way.
# usage: esysparticle bonded_servo.py [NWORKERS]
import sys
from esys.lsm import *
from esys.lsm.util import *

nw = int(sys.argv[1]) if len(sys.argv) > 1 else 1
sim = LsmMpi(numWorkerProcesses=nw, mpiDimList=[nw, 1, 1])
sim.initNeighbourSearch(particleType="NRotSphere", gridSpacing=2.5, verletDist=0.2)
sim.setSpatialDomain(BoundingBox(Vec3(-10, -10, -10), Vec3(10, 10, 10)))
sim.setTimeStepSize(1e-3)
N = 300
sim.setNumTimeSteps(N)
for i, (x, r) in enumerate([(-2.0, 0.5), (0.3, 0.7), (2.0, 0.4)]):
    p = NRotSphere(id=i, posn=Vec3(x, 0.5, 0), radius=r, mass=1.0)
    p.setTag(1)
    sim.createParticle(p)
sim.createWall(name="w", posn=Vec3(0, 0, 0), normal=Vec3(0, 1, 0))
sim.createInteractionGroup(NRotBondedWallPrms(name="wb", wallName="w", normalK=100.0, particleTag=1))


class Servo(Runnable):
    def __init__(self):
        Runnable.__init__(self)

    def run(self):
        sim.applyForceToWall("wb", Vec3(0.3, -1.0, 0.0))


servo = Servo()
sim.addPreTimeStepRunnable(servo)
sim.createFieldSaver(WallVectorFieldSaverPrms(wallName="w", fieldName="Position", fileName="wall_pos.dat", fileFormat="RAW_SERIES", beginTimeStep=0, endTimeStep=N, timeStepIncr=1))
sim.createFieldSaver(WallVectorFieldSaverPrms(wallName="w", fieldName="Force", fileName="wall_force.dat", fileFormat="RAW_SERIES", beginTimeStep=0, endTimeStep=N, timeStepIncr=1))
sim.createFieldSaver(ParticleVectorFieldSaverPrms(fieldName="position", fileName="pos", fileFormat="RAW_WITH_ID", beginTimeStep=0, endTimeStep=N, timeStepIncr=100))
sim.run()
