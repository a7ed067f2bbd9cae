# BuoyancyPrms reference deck: six RotSpheres (three lighter, three heavier than the fluid) under gravity
# cross the free surface of a fluid (fluidHeight along -acceleration); a second, tilted Buoyancy group made
# with the deprecated sim.createBuoyancy acts on everything as well. Found law
# (reference_data/esys/findings/laws_extra.md): F = -acceleration*fluidDensity*V_submerged (spherical cap),
# at the centre, no drag, no moment.
# usage: esysparticle buoyancy.py [LAYOUT]      (LAYOUT = NWORKERS along x, or AxBxC)
import sys
from esys.lsm import *
from esys.lsm.util import *

layout = sys.argv[1] if len(sys.argv) > 1 else "1"
dims = [int(v) for v in layout.split("x")] if "x" in layout else [int(layout), 1, 1]
sim = LsmMpi(numWorkerProcesses=dims[0] * dims[1] * dims[2], mpiDimList=dims)
sim.initNeighbourSearch(particleType="RotSphere", gridSpacing=2.5e-3, verletDist=2.0e-4)
sim.setSpatialDomain(BoundingBox(Vec3(-0.01, -0.01, -0.01), Vec3(0.01, 0.01, 0.01)))
dt = 1.0e-5
sim.setTimeStepSize(dt)
nsteps = 2000
sim.setNumTimeSteps(nsteps)

H = 1.0e-3
specs = [  # (x, y, radius, tag): tag 1 = density 500 (floats), tag 2 = 2650 (sinks)
    (-7.5e-3, H + 1.5e-3, 1.0e-3, 2), (-4.5e-3, H + 0.4e-3, 0.8e-3, 2), (-1.5e-3, H - 0.3e-3, 0.6e-3, 2),
    (1.5e-3, H - 2.0e-3, 1.0e-3, 1), (4.5e-3, H - 0.5e-3, 0.7e-3, 1), (7.5e-3, H + 0.2e-3, 0.9e-3, 1)]
for i, (x, y, r, tag) in enumerate(specs):
    p = RotSphere(id=i, posn=Vec3(x, y, 0.0), radius=r, mass=1.0)
    p.setTag(tag)
    sim.createParticle(p)
sim.setParticleDensity(tag=1, mask=-1, Density=500.0)
sim.setParticleDensity(tag=2, mask=-1, Density=2650.0)
for i in range(len(specs)):
    sim.setParticleVelocity(i, Vec3(0.0, 0.02 * (i % 3 - 1), 0.0))
    sim.setParticleAngularVelocity(i, Vec3(0.0, 0.0, 10.0 * (i - 2.5)))

sim.createInteractionGroup(GravityPrms(name="gravity", acceleration=Vec3(0.0, -9.81, 0.0)))
sim.createInteractionGroup(BuoyancyPrms(name="buoyancy", acceleration=Vec3(0.0, -9.81, 0.0), fluidDensity=1000.0, fluidHeight=H))
sim.createBuoyancy(BuoyancyPrms(name="buoyancy_tilted", acceleration=Vec3(0.3, -0.4, 0.0), fluidDensity=100.0, fluidHeight=0.5e-3))


def fmt(v):
    return " ".join("%.17g" % c for c in v)


class State(Runnable):
    """full-precision state (position, velocity, F/m) of every particle every 10 steps"""

    def __init__(self):
        Runnable.__init__(self)
        self.out = open("state.txt", "w")

    def run(self):
        t = sim.getTimeStep()
        if t % 10 == 0:
            for p in sorted(sim.getParticleList(), key=lambda q: q.getId()):
                self.out.write("%d %d x %s v %s w %s a %s m %.17g r %.17g\n" % (t, p.getId(), fmt(p.getPosn()), fmt(p.getVelocity()),
                               fmt(p.getAngularVelocity()), fmt(p.getLinearAcceleration()), p.getMass(), p.getRad()))
        if t == nsteps:
            self.out.close()


state = State()
sim.addPostTimeStepRunnable(state)
every = 10
sim.createFieldSaver(ParticleVectorFieldSaverPrms(fieldName="position", fileName="pos_series.dat", fileFormat="RAW_SERIES", beginTimeStep=0, endTimeStep=nsteps, timeStepIncr=every))
sim.createFieldSaver(ParticleVectorFieldSaverPrms(fieldName="velocity", fileName="vel_series.dat", fileFormat="RAW_SERIES", beginTimeStep=0, endTimeStep=nsteps, timeStepIncr=every))
sim.createFieldSaver(ParticleVectorFieldSaverPrms(fieldName="force", fileName="force_series.dat", fileFormat="RAW_SERIES", beginTimeStep=1, endTimeStep=nsteps, timeStepIncr=every))
sim.createFieldSaver(ParticleScalarFieldSaverPrms(fieldName="e_kin", fileName="ekin.dat", fileFormat="SUM", beginTimeStep=0, endTimeStep=nsteps, timeStepIncr=every))
sim.createFieldSaver(ParticleVectorFieldSaverPrms(fieldName="position", fileName="pos", fileFormat="RAW_WITH_ID", beginTimeStep=0, endTimeStep=nsteps, timeStepIncr=every * 50))
sim.run()
