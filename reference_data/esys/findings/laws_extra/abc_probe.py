# ABCDamping probe: free unit-mass RotSpheres (no contacts, no other force) at signed distances s_i from
# the plane (pos=(0,0,0), normal=N), all with velocity V0 (and angular velocity W0); prints the state at
# full precision every step.   usage: esysparticle abc_probe.py TYPE VISC MAXIT C1 VREFX V0X NSTEPS [NX NY NZ]
import sys
from esys.lsm import *
from esys.lsm.util import *
typ = sys.argv[1]; visc = float(sys.argv[2]); maxit = int(sys.argv[3]); c1 = float(sys.argv[4])
vrefx = float(sys.argv[5]); v0 = float(sys.argv[6]); nsteps = int(sys.argv[7])
N = [float(c) for c in sys.argv[8:11]] if len(sys.argv) > 10 else [1.0, 0.0, 0.0]
dists = [-2.0e-3, -1.0e-3, 0.0, 0.5e-3, 1.0e-3, 2.0e-3, 4.0e-3, 8.0e-3, 16.0e-3]
sim = LsmMpi(numWorkerProcesses=1, mpiDimList=[1, 1, 1])
sim.initNeighbourSearch(particleType="RotSphere", gridSpacing=2.5e-3, verletDist=2.0e-4)
sim.setSpatialDomain(BoundingBox(Vec3(-0.05, -0.05, -0.05), Vec3(0.05, 0.05, 0.05)))
sim.setTimeStepSize(1.0e-6)
sim.setNumTimeSteps(nsteps)
for i, s in enumerate(dists):
    q = RotSphere(id=i, posn=Vec3(s, i * 3.0e-3 - 0.012, 0.0), radius=0.5e-3, mass=1.0)
    sim.createParticle(q)
    sim.setParticleVelocity(i, Vec3(v0, 0.5 * v0, 0.0))
    sim.setParticleAngularVelocity(i, Vec3(0.0, 0.0, 100.0 * v0))
import os
if os.environ.get("LAW", "ABC") == "ABC":
    sim.createInteractionGroup(ABCDampingPrms(typ, "abc", visc, maxit, Vec3(vrefx, 0.0, 0.0), Vec3(0.0, 0.0, 0.0), Vec3(*N), c1))
else:   # the ordinary damping of the same type, for comparison
    sim.createInteractionGroup(DampingPrms(typ, "abc", visc, maxit))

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
sim.run()
