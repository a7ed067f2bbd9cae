# VWFrictionPrms reference deck: three pairs of RotSpheres (different radii) meet off-centre with spin.
# In the installed ESyS (Debian 2.3.5, reports 2.3.4) VWFriction exerts only a radius-scaled linear normal
# spring, k = normalK*(0.5*(R1+R2)); staticMu, shearK and alpha have no effect and there are no moments
# (reference_data/esys/findings/laws_extra.md); this deck pins that down, spin and tangential motion included.
# usage: esysparticle vw_friction.py [LAYOUT]      (LAYOUT = NWORKERS along x, or AxBxC)
import sys
from esys.lsm import *
from esys.lsm.util import *

layout = sys.argv[1] if len(sys.argv) > 1 else "1"
dims = [int(v) for v in layout.split("x")] if "x" in layout else [int(layout), 1, 1]
sim = LsmMpi(numWorkerProcesses=dims[0] * dims[1] * dims[2], mpiDimList=dims)
sim.initNeighbourSearch(particleType="RotSphere", gridSpacing=2.5e-3, verletDist=2.0e-4)
sim.setSpatialDomain(BoundingBox(Vec3(-0.01, -0.01, -0.01), Vec3(0.01, 0.01, 0.02)))
dt = 2.0e-6
sim.setTimeStepSize(dt)
nsteps = 1500
sim.setNumTimeSteps(nsteps)

pairs = [(1.0e-3, 0.6e-3), (0.5e-3, 0.5e-3), (2.0e-3, 0.4e-3)]
for i, (ra, rb) in enumerate(pairs):
    z = i * 7.0e-3
    a = RotSphere(id=2 * i, posn=Vec3(-ra - 0.05e-3, 0.0, z), radius=ra, mass=1.0)
    b = RotSphere(id=2 * i + 1, posn=Vec3(rb, 0.3 * rb, z + 0.1 * rb), radius=rb, mass=1.0)
    a.setTag(1)
    b.setTag(2)
    sim.createParticle(a)
    sim.createParticle(b)
sim.setParticleDensity(tag=1, mask=-1, Density=2650.0)
sim.setParticleDensity(tag=2, mask=-1, Density=2650.0)
for i in range(len(pairs)):
    sim.setParticleVelocity(2 * i, Vec3(0.2, 0.0, 0.0))
    sim.setParticleVelocity(2 * i + 1, Vec3(-0.1, -0.05, 0.01))
    sim.setParticleAngularVelocity(2 * i, Vec3(0.0, 0.0, 30.0))
    sim.setParticleAngularVelocity(2 * i + 1, Vec3(5.0, 0.0, -20.0))

# normalK = 50/0.8e-3 etc. gives k of a few tens of N/m: contacts of a few hundred steps
sim.createInteractionGroup(VWFrictionPrms(name="pp", normalK=6.25e4, staticMu=0.4, shearK=5.0e4, alpha=0.5))


def fmt(v):
    return " ".join("%.17g" % c for c in v)


class State(Runnable):
    """full-precision state (position, velocity, angular velocity, F/m) of every particle every 10 steps"""

    def __init__(self):
        Runnable.__init__(self)
        self.out = open("state.txt", "w")

    def run(self):
        t = sim.getTimeStep()
        if t % 10 == 0:
            for p in sorted(sim.getParticleList(), key=lambda q: q.getId()):
                self.out.write("%d %d x %s v %s w %s a %s\n" % (t, p.getId(), fmt(p.getPosn()), fmt(p.getVelocity()),
                               fmt(p.getAngularVelocity()), fmt(p.getLinearAcceleration())))
        if t == nsteps:
            self.out.close()


state = State()
sim.addPostTimeStepRunnable(state)
every = 10
sim.createFieldSaver(ParticleVectorFieldSaverPrms(fieldName="position", fileName="pos", fileFormat="RAW_WITH_ID", beginTimeStep=0, endTimeStep=nsteps, timeStepIncr=every * 25))
sim.createFieldSaver(ParticleVectorFieldSaverPrms(fieldName="velocity", fileName="vel_series.dat", fileFormat="RAW_SERIES", beginTimeStep=0, endTimeStep=nsteps, timeStepIncr=every))
sim.createFieldSaver(ParticleVectorFieldSaverPrms(fieldName="ang_velocity", fileName="angvel_series.dat", fileFormat="RAW_SERIES", beginTimeStep=0, endTimeStep=nsteps, timeStepIncr=every))
sim.createFieldSaver(ParticleScalarFieldSaverPrms(fieldName="e_kin", fileName="ekin.dat", fileFormat="SUM", beginTimeStep=0, endTimeStep=nsteps, timeStepIncr=every))
sim.createFieldSaver(ParticleVectorFieldSaverPrms(fieldName="force", fileName="force_series.dat", fileFormat="RAW_SERIES", beginTimeStep=1, endTimeStep=nsteps, timeStepIncr=every))
sim.createFieldSaver(InteractionScalarFieldSaverPrms(interactionName="pp", fieldName="potential_energy", fileName="epot.dat", fileFormat="SUM", beginTimeStep=0, endTimeStep=nsteps, timeStepIncr=every))
sim.createFieldSaver(InteractionScalarFieldSaverPrms(interactionName="pp", fieldName="count", fileName="count.dat", fileFormat="SUM", beginTimeStep=0, endTimeStep=nsteps, timeStepIncr=every))
sim.createFieldSaver(InteractionScalarFieldSaverPrms(interactionName="pp", fieldName="slipping", fileName="slipping.dat", fileFormat="SUM", beginTimeStep=0, endTimeStep=nsteps, timeStepIncr=every))
sim.createFieldSaver(InteractionVectorFieldSaverPrms(interactionName="pp", fieldName="force", fileName="iforce", fileFormat="RAW_WITH_ID", beginTimeStep=0, endTimeStep=nsteps, timeStepIncr=every * 25))
sim.createFieldSaver(InteractionVectorFieldSaverPrms(interactionName="pp", fieldName="normal_force", fileName="inforce", fileFormat="RAW_WITH_ID", beginTimeStep=0, endTimeStep=nsteps, timeStepIncr=every * 25))
sim.run()
