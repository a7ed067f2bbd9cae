# ABCDampingPrms reference deck: four spinning RotSpheres fall under gravity onto an elastic floor wall,
# damped by ABCDampingPrms of both types ('Damping' on v, 'RotDamping' on the angular velocity), each
# with a non-zero Vref. Found law (reference_data/esys/findings/laws_extra.md): identical to
# DampingPrms(type, name, viscosity, maxIterations) with the reference velocity Vref subtracted
# (v_rel = v - Vref, resp. w - Vref); pos, normal and c1 have no effect in the installed ESyS.
# usage: esysparticle abc_damping.py [LAYOUT]      (LAYOUT = NWORKERS along x, or AxBxC)
import sys
from esys.lsm import *
from esys.lsm.util import *

layout = sys.argv[1] if len(sys.argv) > 1 else "1"
dims = [int(v) for v in layout.split("x")] if "x" in layout else [int(layout), 1, 1]
sim = LsmMpi(numWorkerProcesses=dims[0] * dims[1] * dims[2], mpiDimList=dims)
sim.initNeighbourSearch(particleType="RotSphere", gridSpacing=2.5e-3, verletDist=2.0e-4)
sim.setSpatialDomain(BoundingBox(Vec3(-0.01, -0.002, -0.01), Vec3(0.01, 0.01, 0.01)))
dt = 2.0e-6
sim.setTimeStepSize(dt)
nsteps = 3000
sim.setNumTimeSteps(nsteps)

specs = [(-6.0e-3, 1.2e-3, 1.0e-3), (-2.0e-3, 2.0e-3, 0.8e-3), (2.0e-3, 0.9e-3, 0.6e-3), (6.0e-3, 3.0e-3, 1.0e-3)]
for i, (x, y, r) in enumerate(specs):
    p = RotSphere(id=i, posn=Vec3(x, y, 0.1e-3 * i), radius=r, mass=1.0)
    p.setTag(1)
    sim.createParticle(p)
sim.setParticleDensity(tag=1, mask=-1, Density=2650.0)
for i in range(len(specs)):
    sim.setParticleVelocity(i, Vec3(0.05 * (i - 1.5), -0.2, 0.01 * i))
    sim.setParticleAngularVelocity(i, Vec3(20.0, -10.0 * i, 40.0 - 15.0 * i))

sim.createInteractionGroup(GravityPrms(name="gravity", acceleration=Vec3(0.0, -9.81, 0.0)))
sim.createWall(name="floor", posn=Vec3(0.0, 0.0, 0.0), normal=Vec3(0.0, 1.0, 0.0))
sim.createInteractionGroup(NRotElasticWallPrms(name="floorWall", wallName="floor", normalK=1.0e5))
sim.createInteractionGroup(ABCDampingPrms("Damping", "abcLin", 200.0, 100, Vec3(0.01, -0.02, 0.0), Vec3(0.0, 0.0, 0.0), Vec3(0.0, 1.0, 0.0), 500.0))
sim.createInteractionGroup(ABCDampingPrms("RotDamping", "abcRot", 300.0, 100, Vec3(5.0, 0.0, -2.0), Vec3(0.0, 2.0e-3, 0.0), Vec3(1.0, 0.0, 0.0), 1000.0))


def fmt(v):
    return " ".join("%.17g" % c for c in v)


class State(Runnable):
    """full-precision state (position, velocity, angular velocity, F/m, M/I) of every particle every 10 steps"""

    def __init__(self):
        Runnable.__init__(self)
        self.out = open("state.txt", "w")

    def run(self):
        t = sim.getTimeStep()
        if t % 10 == 0:
            for p in sorted(sim.getParticleList(), key=lambda q: q.getId()):
                self.out.write("%d %d x %s v %s w %s a %s aa %s\n" % (t, p.getId(), fmt(p.getPosn()), fmt(p.getVelocity()),
                               fmt(p.getAngularVelocity()), fmt(p.getLinearAcceleration()), fmt(p.getAngularAcceleration())))
        if t == nsteps:
            self.out.close()


state = State()
sim.addPostTimeStepRunnable(state)
every = 10
sim.createFieldSaver(ParticleVectorFieldSaverPrms(fieldName="velocity", fileName="vel_series.dat", fileFormat="RAW_SERIES", beginTimeStep=0, endTimeStep=nsteps, timeStepIncr=every))
sim.createFieldSaver(ParticleVectorFieldSaverPrms(fieldName="ang_velocity", fileName="angvel_series.dat", fileFormat="RAW_SERIES", beginTimeStep=0, endTimeStep=nsteps, timeStepIncr=every))
sim.createFieldSaver(ParticleVectorFieldSaverPrms(fieldName="force", fileName="force_series.dat", fileFormat="RAW_SERIES", beginTimeStep=1, endTimeStep=nsteps, timeStepIncr=every))
sim.createFieldSaver(ParticleScalarFieldSaverPrms(fieldName="e_kin", fileName="ekin.dat", fileFormat="SUM", beginTimeStep=0, endTimeStep=nsteps, timeStepIncr=every))
sim.createFieldSaver(ParticleScalarFieldSaverPrms(fieldName="e_kin_rot", fileName="ekin_rot.dat", fileFormat="SUM", beginTimeStep=0, endTimeStep=nsteps, timeStepIncr=every))
sim.createFieldSaver(WallVectorFieldSaverPrms(wallName="floor", fieldName="Force", fileName="floor_force.dat", fileFormat="RAW_SERIES", beginTimeStep=0, endTimeStep=nsteps, timeStepIncr=every))
sim.createFieldSaver(ParticleVectorFieldSaverPrms(fieldName="position", fileName="pos", fileFormat="RAW_WITH_ID", beginTimeStep=0, endTimeStep=nsteps, timeStepIncr=every * 50))
sim.run()
