# Granular column collapse in plane strain, the seed paper's study (Utili et al. 2015), as an
# ESyS-Particle deck. esys-rs runs it with the paper's rolling-resistance law and its runtime
# analyses; real ESyS-Particle 2.3.5 runs the same deck with RotFriction (it has no rolling law)
# and without the esys-rs savers.
#
# usage: esys-rs run collapse.py [key=value ...] [params=FILE]
#   FILE holds the same key = value lines (# comments); command-line pairs override it.
# Frame (ESyS's, so the periodic direction is X'): X' out-of-plane (periodic, width W), Y' up,
# Z' run-out. Tags: 1 = fixed rough floor, 2 = column (`esys-rs pack-column` writes such a .geo).
# Phases: settle (settleT > 0: behind walls A at Z' = 0 and gate B at Z' = Li, with damping), then
# the gate, the damping and the settling contacts are removed at once and the collapse runs for
# runT time units T = t/sqrt(Hi/g) with fresh contact history.
# Outputs (current folder): run.json (what `esys-rs analyze .` needs), snap.N.dat (column
# velocities, every snapT), and with esys-rs energy.csv (the budget by mechanism) and flux.csv /
# flux_layers.csv (sections A-E); `esys-rs analyze .` turns them into the report.
import sys
import math
from esys.lsm import *
from esys.lsm.util import *
import esys.lsm as lsm

# ---- parameters: defaults are the CASE.md "physics" variant on its settled packing ----
P = {
    "geo": "small_settled.geo", "W": 0.01, "Li": 0.02, "Hi": 0.04, "floorLength": 0.15,
    "rho": 2650.0, "g": 9.81, "Kn": 6.0e3, "ksRatio": 0.9, "mu": 0.5774,
    "beta": 1.0, "eta": 0.1, "alpha": 0.0, "rollingRadius": "mean",
    "dt": 1.5e-6, "settleT": 0.0, "settleViscosity": 20.0, "settleDamping": 0.5,
    "runT": 7.05, "snapT": 0.25, "sampleT": 0.05, "sections": "1.5,2,2.5,3,3.5", "layers": 5,
    "rMax": 1.0e-3, "rMean": 0.608e-3, "series": "", "layout": "2",
    "settleBeta": -1.0, "settleEta": -1.0,
}
INTS = ["layers"]
STRS = ["geo", "rollingRadius", "sections", "series", "layout"]


def setp(k, v):
    if k not in P:
        raise SystemExit("collapse.py: unknown parameter '%s'; known: %s" % (k, ", ".join(sorted(P.keys()))))
    if k in STRS:
        P[k] = v
    elif k in INTS:
        P[k] = int(v)
    else:
        P[k] = float(v)


args = sys.argv[1:]
for a in args:
    if a.startswith("params="):
        for line in open(a[7:]).read().split("\n"):
            line = line.split("#")[0].strip()
            if line:
                kv = line.split("=")
                setp(kv[0].strip(), kv[1].strip())
for a in args:
    if not a.startswith("params="):
        if "=" not in a:
            raise SystemExit("collapse.py: arguments are key=value, found '%s'" % a)
        kv = a.split("=")
        setp(kv[0], kv[1])

ESYS_RS = hasattr(lsm, "RollingFrictionPrms")
W, Li, Hi, g, dt, rho = P["W"], P["Li"], P["Hi"], P["g"], P["dt"], P["rho"]
floor_top = 2.0 * P["rMax"]
tscale = math.sqrt(Hi / g)
# sampling grids: snapshots every snapT on the grid of the samples (sampleT), settling a whole
# number of samples, so every output of the collapse lines up with its start
sample_incr = max(1, int(round(P["sampleT"] * tscale / dt)))
snap_incr = sample_incr * max(1, int(round(P["snapT"] / P["sampleT"])))
n_settle = sample_incr * int(round(P["settleT"] * tscale / dt / sample_incr))
n_run = int(math.ceil(P["runT"] * tscale / dt / snap_incr)) * snap_incr
nsteps = n_settle + n_run
sections = [float(s) * Li for s in P["sections"].split(",")]
layout = P["layout"]
dims = [int(v) for v in layout.split("x")] if "x" in layout else [int(layout), 1, 1]

sim = LsmMpi(numWorkerProcesses=dims[0] * dims[1] * dims[2], mpiDimList=dims)
sim.initNeighbourSearch(particleType="RotSphere", gridSpacing=2.0 * P["rMax"] + 4.0e-4, verletDist=2.0e-4)
sim.setTimeStepSize(dt)
sim.setNumTimeSteps(nsteps)
zmax = P["floorLength"] + 0.005
ymax = floor_top + 3.0 * Hi + 0.01
sim.setSpatialDomain(bBox=BoundingBox(Vec3(0.0, -0.005, -0.005), Vec3(W, ymax, zmax)), circDimList=[True, False, False])
sim.readGeometry(P["geo"])
sim.setParticleDensity(tag=1, mask=-1, Density=rho)
sim.setParticleDensity(tag=2, mask=-1, Density=rho)
sim.setParticleNonDynamic(1)
sim.createInteractionGroup(GravityPrms(name="gravity", acceleration=Vec3(0.0, -g, 0.0)))

Kn = P["Kn"]
Ks = P["ksRatio"] * Kn
mu = P["mu"]
rolling = P["beta"] > 0.0 or P["eta"] > 0.0 or P["alpha"] > 0.0


def contact_law(name, damping, beta, eta):
    if ESYS_RS:
        return RollingFrictionPrms(name=name, normalK=Kn, dynamicMu=mu, staticMu=mu, shearK=Ks, beta=beta, eta=eta,
                                   normalDampingRatio=damping, shearDampingRatio=damping, scaling=False, rollingRadius=P["rollingRadius"])
    return RotFrictionPrms(name=name, normalK=Kn, dynamicMu=mu, staticMu=mu, shearK=Ks, scaling=False, rigid=False, meanR_scaling=True)


if rolling and not ESYS_RS:
    print("collapse.py: this ESyS has no rolling resistance or contact damping: running RotFriction (beta = eta = alpha = 0)")

# walls: ESyS wall stiffness is pi R normalK, so normalK = Kn/(pi Rmean) gives Kn for the mean radius
kw = Kn / (math.pi * P["rMean"])
sim.createWall(name="wallA", posn=Vec3(0.0, 0.0, 0.0), normal=Vec3(0.0, 0.0, 1.0))
sim.createInteractionGroup(NRotElasticWallPrms(name="wallA_int", wallName="wallA", normalK=kw))
# a frictionless safety plane under the floor (grains that slip between floor spheres or run off
# the end of the floor stop there instead of leaving the domain)
sim.createWall(name="bottom", posn=Vec3(0.0, 0.0, 0.0), normal=Vec3(0.0, 1.0, 0.0))
sim.createInteractionGroup(NRotElasticWallPrms(name="bottom_int", wallName="bottom", normalK=kw))
if n_settle > 0:
    sim.createWall(name="gateB", posn=Vec3(0.0, 0.0, Li), normal=Vec3(0.0, 0.0, -1.0))
    sim.createInteractionGroup(NRotElasticWallPrms(name="gateB_int", wallName="gateB", normalK=kw))
    # settling law: the run's unless settleBeta/settleEta say otherwise (a study settles every
    # series with the same law, so all start from the same kind of packing)
    sb = P["beta"] if P["settleBeta"] < 0.0 else P["settleBeta"]
    se = P["eta"] if P["settleEta"] < 0.0 else P["settleEta"]
    sim.createInteractionGroup(contact_law("settle_contacts", P["settleDamping"] if ESYS_RS else 0.0, sb, se))
    sim.createInteractionGroup(LinDampingPrms(name="settle_damping", viscosity=P["settleViscosity"], maxIterations=100))
else:
    sim.createInteractionGroup(contact_law("contacts", P["alpha"], P["beta"], P["eta"]))

# ---- outputs ----
sim.createFieldSaver(TaggedParticleVectorFieldSaverPrms(fieldName="velocity", fileName="snap", fileFormat="RAW_WITH_ID", beginTimeStep=n_settle, endTimeStep=nsteps, timeStepIncr=snap_incr, tag=2, mask=-1))
if ESYS_RS:
    sim.createFieldSaver(EnergyBudgetSaverPrms(fileName="energy.csv", beginTimeStep=0, endTimeStep=nsteps, timeStepIncr=sample_incr))
    sim.createFieldSaver(FluxPlaneSaverPrms(fileName="flux.csv", positions=sections, beginTimeStep=n_settle, endTimeStep=nsteps, timeStepIncr=sample_incr,
                                            normal=Vec3(0.0, 0.0, 1.0), up=Vec3(0.0, 1.0, 0.0), base=floor_top, layers=P["layers"], tag=2, mask=-1))
else:
    sim.createFieldSaver(TaggedParticleScalarFieldSaverPrms(fieldName="e_kin_linear", fileName="e_kin_linear.dat", fileFormat="SUM", beginTimeStep=0, endTimeStep=nsteps, timeStepIncr=sample_incr, tag=2, mask=-1))
    sim.createFieldSaver(TaggedParticleScalarFieldSaverPrms(fieldName="e_kin_rot", fileName="e_kin_rot.dat", fileFormat="SUM", beginTimeStep=0, endTimeStep=nsteps, timeStepIncr=sample_incr, tag=2, mask=-1))

out = open("run.json", "w")
out.write("{\n")
out.write('  "deck": "collapse.py", "engine": "%s", "series": "%s",\n' % ("esys-rs" if ESYS_RS else "esys-particle", P["series"]))
out.write('  "frame": "esys", "geo": "%s", "width": %.9g, "li": %.9g, "hi_nominal": %.9g, "floor_top": %.9g, "floor_length": %.9g,\n' % (P["geo"], W, Li, Hi, floor_top, P["floorLength"]))
out.write('  "g": %.9g, "rho": %.9g, "dt": %.9g, "collapse_step": %d, "nsteps": %d, "snap_incr": %d, "sample_incr": %d,\n' % (g, rho, dt, n_settle, nsteps, snap_incr, sample_incr))
out.write('  "kn": %.9g, "ks": %.9g, "mu": %.9g, "beta": %.9g, "eta": %.9g, "alpha": %.9g, "rolling_radius": "%s", "rolling_law": %s,\n' % (Kn, Ks, mu, P["beta"], P["eta"], P["alpha"], P["rollingRadius"], "true" if ESYS_RS else "false"))
out.write('  "sections": [%s], "layers": %d\n' % (", ".join(["%.9g" % s for s in sections]), P["layers"]))
out.write("}\n")
out.close()


class Collapse(Runnable):
    """At the end of settling: remove gate B, the settling damping and contacts at once, and start
    the collapse with fresh contact history."""

    def __init__(self, sim):
        Runnable.__init__(self)
        self.sim = sim

    def run(self):
        if self.sim.getTimeStep() == n_settle and n_settle > 0:
            self.sim.removeInteractionGroup("gateB_int")
            self.sim.removeInteractionGroup("settle_damping")
            self.sim.removeInteractionGroup("settle_contacts")
            self.sim.createInteractionGroup(contact_law("contacts", P["alpha"], P["beta"], P["eta"]))


phases = Collapse(sim)
sim.addPostTimeStepRunnable(phases)
sim.run()
