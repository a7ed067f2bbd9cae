# VWFriction probe: pairs of frozen (non-dynamic) particles, fixed overlap, p2 of each pair given a
# constant tangential velocity (different per pair); prints per step the force on each particle at
# full precision (getLinearAcceleration*mass) and tries interaction field names.
# usage: esysparticle vw_probe.py PTYPE ALPHA MU NSTEPS [fieldsonly]
import sys
from esys.lsm import *
from esys.lsm.util import *
ptype = sys.argv[1]; alpha = float(sys.argv[2]); mu = float(sys.argv[3]); nsteps = int(sys.argv[4])
r1, r2 = 1.0e-3, 0.5e-3
delta = 1.0e-5
dt = 1.0e-6
vels = [0.0, 0.001, 0.01, 0.1, 1.0, 3.0]
sim = LsmMpi(numWorkerProcesses=1, mpiDimList=[1, 1, 1])
sim.initNeighbourSearch(particleType=ptype, gridSpacing=4.0e-3, verletDist=2.0e-4)
sim.setSpatialDomain(BoundingBox(Vec3(-0.01, -0.01, -0.01), Vec3(0.01, 0.01, 0.05)))
sim.setTimeStepSize(dt)
sim.setNumTimeSteps(nsteps)
P = NRotSphere if ptype == "NRotSphere" else RotSphere
for i, v in enumerate(vels):
    z = i * 6.0e-3
    a = P(id=2 * i, posn=Vec3(0, 0, z), radius=r1, mass=1.0)
    b = P(id=2 * i + 1, posn=Vec3(r1 + r2 - delta, 0, z), radius=r2, mass=1.0)
    a.setTag(1); b.setTag(1)
    sim.createParticle(a); sim.createParticle(b)
sim.setParticleNonDynamic(1)
K, KS = 3.0e5, 2.7e5
sim.createInteractionGroup(VWFrictionPrms(name="pp", normalK=K, staticMu=mu, shearK=KS, alpha=alpha))

def fmt(v):
    return " ".join(repr(c) for c in v)

class Drive(Runnable):
    def __init__(self):
        Runnable.__init__(self)
    def run(self):
        for i, v in enumerate(vels):
            sim.setParticleVelocity(2 * i + 1, Vec3(0, v, 0))
class Probe(Runnable):
    def __init__(self):
        Runnable.__init__(self)
        self.out = open("vw_out.txt", "w")
    def run(self):
        t = sim.getTimeStep()
        for p in sorted(sim.getParticleList(), key=lambda q: q.getId()):
            self.out.write("%d %d a %s v %s m %r\n" % (t, p.getId(), fmt(p.getLinearAcceleration()), fmt(p.getVelocity()), p.getMass()))
        if t == nsteps:
            self.out.close()
d = Drive(); pr = Probe()
sim.addPreTimeStepRunnable(d)
sim.addPostTimeStepRunnable(pr)
FV = [a[4:] for a in sys.argv if a.startswith("vec:")]
FS = [a[4:] for a in sys.argv if a.startswith("sca:")]
for f in FV:
    sim.createFieldSaver(InteractionVectorFieldSaverPrms(interactionName="pp", fieldName=f, fileName="iv_" + f, fileFormat="RAW_WITH_ID", beginTimeStep=1, endTimeStep=nsteps, timeStepIncr=1))
for f in FS:
    sim.createFieldSaver(InteractionScalarFieldSaverPrms(interactionName="pp", fieldName=f, fileName="is_" + f + ".dat", fileFormat="SUM", beginTimeStep=1, endTimeStep=nsteps, timeStepIncr=1))
sim.createFieldSaver(ParticleVectorFieldSaverPrms(fieldName="force", fileName="pforce", fileFormat="RAW_WITH_ID", beginTimeStep=1, endTimeStep=nsteps, timeStepIncr=1))
sim.run()
