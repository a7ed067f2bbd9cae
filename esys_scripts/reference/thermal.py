# Thermal particles for comparing esys-rs with ESyS-Particle: RotThermalSphere + RotThermalFriction (+ RotThermalElastic).
# usage: esysparticle thermal.py LAW [LAYOUT]
#   LAW: RotThermalFriction | RotThermalElastic (the one group "pp", acting on every pair)
#   LAYOUT: N workers along x, or AxBxC; esys-rs runs any layout as one process
# Seven RotThermalSpheres at different temperatures, heat capacities and expansion coefficients collide in a cluster that
# straddles x = 0 (the worker boundary of layout 2), with spin. What ESyS 2.3.5 does with them (measured,
# reference_data/esys/findings/thermal.md): the temperatures never change (no conduction, no frictional heating, no
# thermal expansion); RotThermalFriction is a normal spring only, k = K*(2*min(R1,R2)^2/(R1+R2)), no tangential force;
# RotThermalElastic is the same spring with another floating-point form; RotThermalSphere's moment of inertia is
# 0.5*m*R^2 (it only shows with a law that makes moments, which neither thermal law does).
# (ESyS has no createInteractionGroupTagged overload for the thermal Prms.)
import sys, math
from esys.lsm import *
from esys.lsm.util import *

law = sys.argv[1] if len(sys.argv) > 1 else "RotThermalFriction"
layout = sys.argv[2] if len(sys.argv) > 2 else "1"
dims = [int(v) for v in layout.split("x")] if "x" in layout else [int(layout), 1, 1]
sim = LsmMpi(numWorkerProcesses=dims[0] * dims[1] * dims[2], mpiDimList=dims)
sim.initNeighbourSearch(particleType="RotThermalSphere", gridSpacing=2.5e-3, verletDist=2.0e-4)
sim.setSpatialDomain(BoundingBox(Vec3(-0.01, -0.01, -0.01), Vec3(0.01, 0.01, 0.01)))
dt = 2.0e-6
sim.setTimeStepSize(dt)
nsteps = 600
sim.setNumTimeSteps(nsteps)

rho = 2650.0
# id, centre (m), radius (m), temperature, Cp, expansion coefficients (0, 1, 2)
parts = [
    (0, (-2.3e-3, 0.0, 0.0), 1.0e-3, 100.0, 800.0, (1.0e-5, 0.0, 0.0)),
    (1, (-0.72e-3, 0.25e-3, 0.05e-3), 0.6e-3, 0.0, 900.0, (2.0e-5, 1.0e-8, 0.0)),
    (2, (0.62e-3, -0.1e-3, 0.0), 0.8e-3, 50.0, 700.0, (0.0, 0.0, 0.0)),
    (3, (1.9e-3, 0.35e-3, -0.1e-3), 0.5e-3, -20.0, 1000.0, (5.0e-5, 0.0, 1.0e-10)),
    (4, (0.3e-3, 1.45e-3, 0.2e-3), 0.7e-3, 300.0, 500.0, (1.0e-5, 0.0, 0.0)),
    # ids 5 and 6: a separate pair
    (5, (-1.0e-3, -4.0e-3, 0.0), 0.9e-3, 20.0, 600.0, (1.0e-5, 0.0, 0.0)),
    (6, (0.75e-3, -3.7e-3, 0.3e-3), 0.85e-3, 80.0, 650.0, (1.0e-5, 0.0, 0.0)),
]
for (i, x, r, T, cp, ex) in parts:
    p = RotThermalSphere(id=i, posn=Vec3(*x), radius=r, mass=rho * 4.0 / 3.0 * math.pi * r * r * r)
    p.setTag(1 + i)
    p.setTemperature(T)          # also sets the equilibrium temperature ...
    p.setEquilibTemperature(T - 10.0)   # ... so change it afterwards: T != T_eq, still no expansion in ESyS
    p.setCp(cp)
    p.setExpansionCoeff0(ex[0]); p.setExpansionCoeff1(ex[1]); p.setExpansionCoeff2(ex[2])
    sim.createParticle(p)
vel = {0: (0.06, 0.0, 0.0), 1: (0.02, -0.01, 0.0), 2: (-0.01, 0.005, 0.002), 3: (-0.05, -0.01, 0.0), 4: (0.0, -0.04, 0.0),
       5: (0.04, 0.01, 0.0), 6: (-0.03, -0.005, 0.0)}
angvel = {0: (0.0, 0.0, 30.0), 1: (5.0, 0.0, -20.0), 2: (0.0, 10.0, 0.0), 3: (-8.0, 3.0, 0.0), 4: (0.0, 0.0, -15.0),
          5: (2.0, 0.0, 12.0), 6: (0.0, -6.0, 0.0)}
for i, v in vel.items():
    sim.setParticleVelocity(i, Vec3(*v))
for i, w in angvel.items():
    sim.setParticleAngularVelocity(i, Vec3(*w))

# k = K*2*min(R)^2/(R1+R2): ~35-90 N/m here (contacts of a few hundred steps)
if law == "RotThermalFriction":
    sim.createInteractionGroup(RotThermalFrictionPrms("pp", 1.0e5, 0.3, 0.4, 8.0e4, 2.0))
elif law == "RotThermalElastic":
    sim.createInteractionGroup(RotThermalElasticPrms("pp", 1.0e5, 2.0))
else:
    raise SystemExit("unknown law " + law)


def fmt(v):
    return " ".join("%.17g" % c for c in v)


class State(Runnable):
    """full-precision state (x, v, w, F/m, M/I, temperature, radius) of every particle every 10 steps"""

    def __init__(self):
        Runnable.__init__(self)
        self.out = open("state.txt", "w")

    def run(self):
        t = sim.getTimeStep()
        if t % 10 == 0 or t == 1:
            for p in sorted(sim.getParticleList(), key=lambda q: q.getId()):
                self.out.write("%d %d x %s v %s w %s a %s aa %s T %.17g r %.17g\n" % (
                    t, p.getId(), fmt(p.getPosn()), fmt(p.getLinearVelocity()), fmt(p.getAngularVelocity()),
                    fmt(p.getLinearAcceleration()), fmt(p.getAngularAcceleration()), p.getTemperature(), p.getRad()))
        if t == nsteps:
            self.out.close()


state = State()
sim.addPostTimeStepRunnable(state)
every = 10
sim.createFieldSaver(ParticleScalarFieldSaverPrms(fieldName="temperature", fileName="temperature_series.dat", fileFormat="RAW_SERIES", beginTimeStep=0, endTimeStep=nsteps, timeStepIncr=every))
sim.createFieldSaver(ParticleScalarFieldSaverPrms(fieldName="temperature", fileName="temperature_sum.dat", fileFormat="SUM", beginTimeStep=0, endTimeStep=nsteps, timeStepIncr=every))
sim.createFieldSaver(ParticleScalarFieldSaverPrms(fieldName="e_kin", fileName="ekin.dat", fileFormat="SUM", beginTimeStep=0, endTimeStep=nsteps, timeStepIncr=every))
sim.createFieldSaver(ParticleScalarFieldSaverPrms(fieldName="radius", fileName="radius_series.dat", fileFormat="RAW_SERIES", beginTimeStep=0, endTimeStep=nsteps, timeStepIncr=every * 10))
sim.createFieldSaver(ParticleVectorFieldSaverPrms(fieldName="position", fileName="pos", fileFormat="RAW_WITH_ID", beginTimeStep=0, endTimeStep=nsteps, timeStepIncr=every * 20))
sim.createFieldSaver(ParticleVectorFieldSaverPrms(fieldName="velocity", fileName="vel_series.dat", fileFormat="RAW_SERIES", beginTimeStep=0, endTimeStep=nsteps, timeStepIncr=every))
sim.createFieldSaver(ParticleVectorFieldSaverPrms(fieldName="ang_velocity", fileName="angvel_series.dat", fileFormat="RAW_SERIES", beginTimeStep=0, endTimeStep=nsteps, timeStepIncr=every))
sim.createFieldSaver(ParticleVectorFieldSaverPrms(fieldName="force", fileName="force_series.dat", fileFormat="RAW_SERIES", beginTimeStep=1, endTimeStep=nsteps, timeStepIncr=every))
sim.createFieldSaver(InteractionScalarFieldSaverPrms(interactionName="pp", fieldName="potential_energy", fileName="epot.dat", fileFormat="SUM", beginTimeStep=0, endTimeStep=nsteps, timeStepIncr=every))
sim.createFieldSaver(InteractionScalarFieldSaverPrms(interactionName="pp", fieldName="count", fileName="count.dat", fileFormat="SUM", beginTimeStep=0, endTimeStep=nsteps, timeStepIncr=every))
if law == "RotThermalFriction":  # (RotThermalElastic has no slipping field: asking for it segfaults the worker)
    sim.createFieldSaver(InteractionScalarFieldSaverPrms(interactionName="pp", fieldName="slipping", fileName="slipping.dat", fileFormat="SUM", beginTimeStep=0, endTimeStep=nsteps, timeStepIncr=every))
sim.createFieldSaver(InteractionVectorFieldSaverPrms(interactionName="pp", fieldName="force", fileName="iforce", fileFormat="RAW_WITH_ID", beginTimeStep=0, endTimeStep=nsteps, timeStepIncr=every * 20))
sim.run()
