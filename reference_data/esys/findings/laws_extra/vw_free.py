# VWFriction free collisions: 4 pairs of RotSpheres of different radii meeting off-centre with spin
# (both dynamic, densities set); full-precision state of every particle printed every step.
# usage: esysparticle vw_free.py ALPHA MU K KS NSTEPS
import sys
from esys.lsm import *
from esys.lsm.util import *
alpha = float(sys.argv[1]); mu = float(sys.argv[2]); K = float(sys.argv[3]); KS = float(sys.argv[4]); nsteps = int(sys.argv[5])
sim = LsmMpi(numWorkerProcesses=1, mpiDimList=[1, 1, 1])
sim.initNeighbourSearch(particleType="RotSphere", gridSpacing=2.5e-3, verletDist=2.0e-4)
sim.setSpatialDomain(BoundingBox(Vec3(-0.01, -0.01, -0.01), Vec3(0.01, 0.01, 0.04)))
sim.setTimeStepSize(2.0e-6)
sim.setNumTimeSteps(nsteps)
radii = [(1.0e-3, 0.6e-3), (0.5e-3, 0.5e-3), (2.0e-3, 0.4e-3), (0.7e-3, 0.9e-3)]
for i, (ra, rb) in enumerate(radii):
    z = i * 8.0e-3
    a = RotSphere(id=2 * i, posn=Vec3(-ra - 0.05e-3, 0.0, z), radius=ra, mass=1.0)
    b = RotSphere(id=2 * i + 1, posn=Vec3(rb, 0.3 * rb, z + 0.1 * rb), radius=rb, mass=1.0)
    a.setTag(1); b.setTag(1)
    sim.createParticle(a); sim.createParticle(b)
sim.setParticleDensity(tag=1, mask=-1, Density=2650.0)
for i in range(4):
    sim.setParticleVelocity(2 * i, Vec3(0.2, 0.0, 0.0))
    sim.setParticleVelocity(2 * i + 1, Vec3(-0.1, -0.05, 0.01))
    sim.setParticleAngularVelocity(2 * i, Vec3(0.0, 0.0, 30.0))
    sim.setParticleAngularVelocity(2 * i + 1, Vec3(5.0, 0.0, -20.0))
sim.createInteractionGroup(VWFrictionPrms(name="pp", normalK=K, staticMu=mu, shearK=KS, alpha=alpha))

def fmt(v):
    return " ".join(repr(c) for c in v)

class Probe(Runnable):
    def __init__(self):
        Runnable.__init__(self)
        self.out = open("state.txt", "w")
    def run(self):
        t = sim.getTimeStep()
        for p in sorted(sim.getParticleList(), key=lambda q: q.getId()):
            self.out.write("%d %d x %s v %s w %s a %s aa %s m %r r %r\n" % (t, p.getId(), fmt(p.getPosn()), fmt(p.getVelocity()),
                           fmt(p.getAngularVelocity()), fmt(p.getLinearAcceleration()), fmt(p.getAngularAcceleration()), p.getMass(), p.getRad()))
        if t == nsteps:
            self.out.close()
pr = Probe()
sim.addPostTimeStepRunnable(pr)
sim.createFieldSaver(InteractionScalarFieldSaverPrms(interactionName="pp", fieldName="potential_energy", fileName="epot.dat", fileFormat="SUM", beginTimeStep=1, endTimeStep=nsteps, timeStepIncr=1))
sim.createFieldSaver(InteractionScalarFieldSaverPrms(interactionName="pp", fieldName="count", fileName="count.dat", fileFormat="SUM", beginTimeStep=1, endTimeStep=nsteps, timeStepIncr=1))
sim.run()
