# VWFriction probe 2: pairs (big R1 frozen, small R2 dynamic with mass M); each step (pre) the small
# particle's velocity is reset to (0, v_i, 0) (v_i different per pair) so it slides tangentially at a
# controlled speed; post-step the state of every particle is printed at full precision
# (positions, velocities, getLinearAcceleration = F/m).
# usage: esysparticle vw_probe2.py ALPHA MU K KS NSTEPS V1,V2,... [R1 R2 DELTA]
import sys
from esys.lsm import *
from esys.lsm.util import *
alpha = float(sys.argv[1]); mu = float(sys.argv[2]); K = float(sys.argv[3]); KS = float(sys.argv[4])
nsteps = int(sys.argv[5]); vels = [float(v) for v in sys.argv[6].split(",")]
r1 = float(sys.argv[7]) if len(sys.argv) > 7 else 1.0e-3
r2 = float(sys.argv[8]) if len(sys.argv) > 8 else 0.5e-3
delta = float(sys.argv[9]) if len(sys.argv) > 9 else 1.0e-5
M = 1.0e3
import os
LAW = os.environ.get("LAW", "VW")
BOTH = os.environ.get("BOTH", "0") == "1"     # both particles dynamic, driven at -v/2 and +v/2
SPIN = float(os.environ.get("SPIN", "0"))      # angular velocity (z) given to the small particle
PT = os.environ.get("PT", "RotSphere")         # particle type
PC = RotSphere if PT == "RotSphere" else NRotSphere
dt = 1.0e-6
sim = LsmMpi(numWorkerProcesses=1, mpiDimList=[1, 1, 1])
sim.initNeighbourSearch(particleType=PT, gridSpacing=4.0e-3, verletDist=2.0e-4)
sim.setSpatialDomain(BoundingBox(Vec3(-0.01, -0.01, -0.01), Vec3(0.01, 0.01, 0.1)))
sim.setTimeStepSize(dt)
sim.setNumTimeSteps(nsteps)
for i, v in enumerate(vels):
    z = i * 6.0e-3
    a = PC(id=2 * i, posn=Vec3(0, 0, z), radius=r1, mass=M if BOTH else 1.0)
    b = PC(id=2 * i + 1, posn=Vec3(r1 + r2 - delta, 0, z), radius=r2, mass=M)
    a.setTag(1); b.setTag(2)
    sim.createParticle(a); sim.createParticle(b)
if LAW == "VW":
    sim.createInteractionGroup(VWFrictionPrms(name="pp", normalK=K, staticMu=mu, shearK=KS, alpha=alpha))
else:
    sim.createInteractionGroup(RotFrictionPrms(name="pp", normalK=K, dynamicMu=mu, staticMu=mu, shearK=KS, scaling=False))
if not BOTH:
    sim.setParticleNonDynamic(1)

def fmt(v):
    return " ".join(repr(c) for c in v)

class Drive(Runnable):
    def __init__(self):
        Runnable.__init__(self)
    def run(self):
        for i, v in enumerate(vels):
            if BOTH:
                sim.setParticleVelocity(2 * i, Vec3(0, -0.5 * v, 0))
                sim.setParticleVelocity(2 * i + 1, Vec3(0, 0.5 * v, 0))
            else:
                sim.setParticleVelocity(2 * i + 1, Vec3(0, v, 0))
            if PT == "RotSphere":
                sim.setParticleAngularVelocity(2 * i + 1, Vec3(0, 0, SPIN))
class Probe(Runnable):
    def __init__(self):
        Runnable.__init__(self)
        self.out = open("vw_out.txt", "w")
    def run(self):
        t = sim.getTimeStep()
        for p in sorted(sim.getParticleList(), key=lambda q: q.getId()):
          if PT != "RotSphere":
            f = p.getForce()
            self.out.write("%d %d x %s v %s w 0 0 0 a %s aa 0 0 0 m %r\n" % (t, p.getId(), fmt(p.getPosn()), fmt(p.getVelocity()), fmt(f / p.getMass()), p.getMass()))
          else:
            self.out.write("%d %d x %s v %s w %s a %s aa %s m %r\n" % (t, p.getId(), fmt(p.getPosn()), fmt(p.getVelocity()),
                           fmt(p.getAngularVelocity()), fmt(p.getLinearAcceleration()), fmt(p.getAngularAcceleration()), p.getMass()))
        if t == nsteps:
            self.out.close()
d = Drive(); pr = Probe()
sim.addPreTimeStepRunnable(d)
sim.addPostTimeStepRunnable(pr)
sim.createFieldSaver(InteractionVectorFieldSaverPrms(interactionName="pp", fieldName="force", fileName="iv_force", fileFormat="RAW_WITH_ID", beginTimeStep=1, endTimeStep=nsteps, timeStepIncr=1))
sim.createFieldSaver(InteractionVectorFieldSaverPrms(interactionName="pp", fieldName="normal_force", fileName="iv_nforce", fileFormat="RAW_WITH_ID", beginTimeStep=1, endTimeStep=nsteps, timeStepIncr=1))
for f in ["potential_energy", "slipping", "sticking", "count", "dissipated_energy", "force_deficit"]:
    sim.createFieldSaver(InteractionScalarFieldSaverPrms(interactionName="pp", fieldName=f, fileName="is_" + f + ".dat", fileFormat="SUM", beginTimeStep=1, endTimeStep=nsteps, timeStepIncr=1))
sim.run()
