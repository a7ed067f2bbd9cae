# Thermal probe: N RotThermalSpheres (or other type), optional frozen positions, state printed at full precision every step.
# usage: esysparticle probe.py CONFIG   (CONFIG is a key in CONFIGS below)
import sys
from esys.lsm import *
from esys.lsm.util import *
cfg = sys.argv[1]
C = dict(ptype="RotThermalSphere", law="TE", K=50.0, KS=40.0, mu=0.3, mus=0.3, diff=1.0e-3, nsteps=50, dt=2.0e-6,
         parts=[(0, (-1.0e-3, 0, 0), 1.0e-3, 100.0, 1.0), (1, (0.55e-3, 0.0, 0), 0.6e-3, 0.0, 1.0)],
         vel={}, angvel={}, frozen=False, density=None, cp=None, eqT=None, exp=None, eqR=None, every=1, extra=[])
CONFIGS = {
    "basic": {},
    "frozen": dict(frozen=True),
    "dens": dict(frozen=True, density=2650.0),
    "cp": dict(frozen=True, cp=(2.0, 5.0)),
}
C.update(CONFIGS[cfg.split(":")[0]])
if ":" in cfg:
    for kv in cfg.split(":")[1:]:
        k, v = kv.split("=")
        C[k] = eval(v)
sim = LsmMpi(numWorkerProcesses=1, mpiDimList=[1, 1, 1])
sim.initNeighbourSearch(particleType=C["ptype"], gridSpacing=2.5e-3, verletDist=2.0e-4)
sim.setSpatialDomain(BoundingBox(Vec3(-0.01, -0.01, -0.01), Vec3(0.01, 0.01, 0.01)))
sim.setTimeStepSize(C["dt"])
nsteps = C["nsteps"]
sim.setNumTimeSteps(nsteps)
P = eval(C["ptype"])
for (i, x, r, T, m) in C["parts"]:
    p = P(id=i, posn=Vec3(*x), radius=r, mass=m)
    p.setTag(1 + i)
    if C["ptype"] == "RotThermalSphere":
        p.setTemperature(T)
        if C["cp"] is not None: p.setCp(C["cp"][i])
        if C["eqT"] is not None: p.setEquilibTemperature(C["eqT"][i])
        if C["exp"] is not None:
            p.setExpansionCoeff0(C["exp"][i][0]); p.setExpansionCoeff1(C["exp"][i][1]); p.setExpansionCoeff2(C["exp"][i][2])
        if C["eqR"] is not None: p.setEquilibRadius(C["eqR"][i])
    sim.createParticle(p)
if C["density"] is not None:
    for (i, x, r, T, m) in C["parts"]:
        sim.setParticleDensity(tag=1 + i, mask=-1, Density=C["density"])
for i, v in C["vel"].items(): sim.setParticleVelocity(i, Vec3(*v))
for i, v in C["angvel"].items(): sim.setParticleAngularVelocity(i, Vec3(*v))
if C["frozen"]:
    for (i, x, r, T, m) in C["parts"]:
        sim.setParticleNonDynamic(i)
law = C["law"]
if law == "TE":
    sim.createInteractionGroup(RotThermalElasticPrms("pp", C["K"], C["diff"]))
elif law == "TF":
    sim.createInteractionGroup(RotThermalFrictionPrms("pp", C["K"], C["mu"], C["mus"], C["KS"], C["diff"]))
elif law == "RE":
    sim.createInteractionGroup(RotElasticPrms(name="pp", normalK=C["K"]))
elif law == "RF":
    sim.createInteractionGroup(RotFrictionPrms(name="pp", normalK=C["K"], dynamicMu=C["mu"], staticMu=C["mus"], shearK=C["KS"], scaling=False))
elif law == "RFs":
    sim.createInteractionGroup(RotFrictionPrms(name="pp", normalK=C["K"], dynamicMu=C["mu"], staticMu=C["mus"], shearK=C["KS"], scaling=True))
elif law == "none":
    pass
for e in C["extra"]:
    exec(e)

def fmt(v):
    return " ".join(repr(c) for c in v)

def g(p, name):
    try:
        return repr(getattr(p, name)())
    except Exception as e:
        return "NA"

class Probe(Runnable):
    def __init__(self):
        Runnable.__init__(self)
        self.out = open("state.txt", "w")
    def run(self):
        t = sim.getTimeStep()
        if t % C["every"] == 0 or t == 1:
            for p in sorted(sim.getParticleList(), key=lambda q: q.getId()):
                self.out.write("%d %d x %s v %s w %s a %s aa %s m %r r %r T %s cp %s eqR %s eqT %s e0 %s e1 %s e2 %s\n" % (
                    t, p.getId(), fmt(p.getPosn()), fmt(p.getLinearVelocity()), fmt(p.getAngularVelocity()),
                    fmt(p.getLinearAcceleration()), fmt(p.getAngularAcceleration()), p.getMass(), p.getRad(),
                    g(p, "getTemperature"), g(p, "getCp"), g(p, "getEquilibRadius"), g(p, "getEquilibTemperature"),
                    g(p, "getExpansionCoeff0"), g(p, "getExpansionCoeff1"), g(p, "getExpansionCoeff2")))
            self.out.flush()
        if t == nsteps:
            self.out.close()
pr = Probe()
sim.addPostTimeStepRunnable(pr)
print("particle list before run:")
for p in sim.getParticleList():
    print(type(p).__name__, p.getId(), g(p, "getTemperature"), g(p, "getCp"), p.getMass())
sim.run()
