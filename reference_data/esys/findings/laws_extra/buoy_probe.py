# Buoyancy probe: RotSpheres (R = 1 mm, density 2650) at centre offsets s_i from the fluid surface,
# along axis AXIS (0=x,1=y,2=z); BuoyancyPrms(acceleration=(AX,AY,AZ), fluidDensity=RHO, fluidHeight=H).
# Full-precision state printed every step.   usage: esysparticle buoy_probe.py AX AY AZ RHO H AXIS NSTEPS [mode]
#   mode "dyn" (default): dynamic particles at rest; "frozen": all non-dynamic; "vel": dynamic, moving at 0.1 m/s
import sys
from esys.lsm import *
from esys.lsm.util import *
ax, ay, az, rho, H = [float(v) for v in sys.argv[1:6]]; axis = int(sys.argv[6]); nsteps = int(sys.argv[7])
mode = sys.argv[8] if len(sys.argv) > 8 else "dyn"
R = 1.0e-3
offs = [-3.0, -1.0, -0.999, -0.75, -0.5, -0.25, 0.0, 0.25, 0.5, 0.75, 0.999, 1.0, 1.001, 3.0]  # in units of R
sim = LsmMpi(numWorkerProcesses=1, mpiDimList=[1, 1, 1])
sim.initNeighbourSearch(particleType="RotSphere", gridSpacing=2.5e-3, verletDist=2.0e-4)
sim.setSpatialDomain(BoundingBox(Vec3(-0.05, -0.05, -0.05), Vec3(0.05, 0.05, 0.05)))
sim.setTimeStepSize(1.0e-6)
sim.setNumTimeSteps(nsteps)
for i, s in enumerate(offs):
    p = [0.0, 0.0, 0.0]
    p[axis] = H + s * R
    p[(axis + 1) % 3] = (i - 7) * 3.0e-3      # spread along another axis (no contacts)
    q = RotSphere(id=i, posn=Vec3(*p), radius=R, mass=1.0)
    q.setTag(1)
    sim.createParticle(q)
if mode != "unitmass":
    sim.setParticleDensity(tag=1, mask=-1, Density=2650.0)
if mode in ("frozen", "unitmass"):
    sim.setParticleNonDynamic(1)
if mode == "vel":
    for i in range(len(offs)):
        sim.setParticleVelocity(i, Vec3(0.1, -0.2, 0.05))
if sys.argv[-1] == "create":
    sim.createBuoyancy(BuoyancyPrms(name="buoy", acceleration=Vec3(ax, ay, az), fluidDensity=rho, fluidHeight=H))
else:
    sim.createInteractionGroup(BuoyancyPrms(name="buoy", acceleration=Vec3(ax, ay, az), fluidDensity=rho, fluidHeight=H))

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
sim.createFieldSaver(ParticleVectorFieldSaverPrms(fieldName="force", fileName="pforce", fileFormat="RAW_WITH_ID", beginTimeStep=1, endTimeStep=nsteps, timeStepIncr=1))
sim.run()
