# Isolated pairs of particles (one pair per z level), each touching with a given overlap, with velocities and spins;
# the full-precision state of every particle is printed every step. Used to fit the normal stiffness and the friction.
# usage: esysparticle pairs.py PTYPE LAW NSTEPS [VMODE]
#   PTYPE: RotThermalSphere | RotSphere | RotSphereVi;  LAW: TE | TF | RE | RF | RFs | TFx (TF with other mu/KS)
#   VMODE: still (no velocities) | move (velocities + spins, default)
import sys
from esys.lsm import *
from esys.lsm.util import *
ptype = sys.argv[1]; law = sys.argv[2]; nsteps = int(sys.argv[3]); vmode = sys.argv[4] if len(sys.argv) > 4 else "move"
sim = LsmMpi(numWorkerProcesses=1, mpiDimList=[1, 1, 1])
sim.initNeighbourSearch(particleType=ptype, gridSpacing=5.0e-3, verletDist=2.0e-4)
sim.setSpatialDomain(BoundingBox(Vec3(-0.01, -0.01, -0.01), Vec3(0.01, 0.01, 0.05)))
sim.setTimeStepSize(2.0e-6)
sim.setNumTimeSteps(nsteps)
# (R1, R2, overlap, T1, T2, cp1, cp2)
pairs = [(1.0e-3, 0.6e-3, 0.05e-3, 100.0, 0.0, 2.0, 5.0), (0.5e-3, 0.5e-3, 0.02e-3, 10.0, 30.0, 1.0, 1.0),
         (2.0e-3, 0.4e-3, 0.1e-3, 50.0, 50.0, 3.0, 0.5), (0.7e-3, 0.9e-3, 0.03e-3, -20.0, 400.0, 1.0e3, 7.0)]
P = eval(ptype)
for i, (ra, rb, ov, ta, tb, ca, cb) in enumerate(pairs):
    z = i * 10.0e-3
    a = P(id=2 * i, posn=Vec3(-ra + 0.5 * ov, 0.0, z), radius=ra, mass=1.0)
    # b offset in y and z so the centre line is oblique
    d = ra + rb - ov
    import math
    ux, uy, uz = 0.8, 0.48, 0.36  # unit vector
    b = P(id=2 * i + 1, posn=Vec3(-ra + 0.5 * ov + d * ux, d * uy, z + d * uz), radius=rb, mass=1.0 + i)
    if ptype == "RotThermalSphere":
        a.setTemperature(ta); b.setTemperature(tb); a.setCp(ca); b.setCp(cb)
    a.setTag(1); b.setTag(1)
    sim.createParticle(a); sim.createParticle(b)
if vmode == "move":
    for i in range(4):
        sim.setParticleVelocity(2 * i, Vec3(0.02, 0.01 * i, 0.0))
        sim.setParticleVelocity(2 * i + 1, Vec3(-0.01, -0.005, 0.003 * i))
        sim.setParticleAngularVelocity(2 * i, Vec3(0.0, 3.0, 30.0))
        sim.setParticleAngularVelocity(2 * i + 1, Vec3(5.0, 0.0, -20.0 + i))
if law == "TE":
    sim.createInteractionGroup(RotThermalElasticPrms("pp", 50.0, 1.0e3))
elif law == "TF":
    sim.createInteractionGroup(RotThermalFrictionPrms("pp", 50.0, 0.3, 0.3, 40.0, 1.0e3))
elif law == "TFx":
    sim.createInteractionGroup(RotThermalFrictionPrms("pp", 80.0, 0.2, 0.5, 1.0e4, 1.0e3))
elif law == "RE":
    sim.createInteractionGroup(RotElasticPrms(name="pp", normalK=50.0))
elif law == "RF":
    sim.createInteractionGroup(RotFrictionPrms(name="pp", normalK=50.0, dynamicMu=0.3, staticMu=0.3, shearK=40.0, scaling=False))
elif law == "RFs":
    sim.createInteractionGroup(RotFrictionPrms(name="pp", normalK=50.0, dynamicMu=0.3, staticMu=0.3, shearK=40.0, scaling=True))

def fmt(v):
    return " ".join(repr(c) for c in v)

def g(p, name):
    try:
        return repr(getattr(p, name)())
    except Exception:
        return "NA"

class Probe(Runnable):
    def __init__(self):
        Runnable.__init__(self)
        self.out = open("state.txt", "w")
    def run(self):
        t = sim.getTimeStep()
        for p in sorted(sim.getParticleList(), key=lambda q: q.getId()):
            self.out.write("%d %d x %s v %s w %s a %s aa %s m %r r %r T %s\n" % (
                t, p.getId(), fmt(p.getPosn()), fmt(p.getLinearVelocity()), fmt(p.getAngularVelocity()),
                fmt(p.getLinearAcceleration()), fmt(p.getAngularAcceleration()), p.getMass(), p.getRad(), g(p, "getTemperature")))
        if t == nsteps:
            self.out.close()
pr = Probe()
sim.addPostTimeStepRunnable(pr)
sim.createFieldSaver(InteractionScalarFieldSaverPrms(interactionName="pp", fieldName="potential_energy", fileName="epot.dat", fileFormat="SUM", beginTimeStep=1, endTimeStep=nsteps, timeStepIncr=1))
sim.createFieldSaver(InteractionScalarFieldSaverPrms(interactionName="pp", fieldName="count", fileName="count.dat", fileFormat="SUM", beginTimeStep=1, endTimeStep=nsteps, timeStepIncr=1))
sim.run()
