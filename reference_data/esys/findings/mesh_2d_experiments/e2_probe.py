# e2: one-step force probe: m=1, dt=1, v0=0 => v(1) = F(x0) exactly. Mesh from createTriMesh.
# usage: e2_probe.py "x,y,z" r K [nodes/faces spec python literal]
import sys, ast
from esys.lsm import *
from esys.lsm.util import *
x = [float(v) for v in sys.argv[1].split(",")]
r = float(sys.argv[2]); K = float(sys.argv[3])
spec = ast.literal_eval(sys.argv[4]) if len(sys.argv) > 4 else None
sim = LsmMpi(numWorkerProcesses=1, mpiDimList=[1, 1, 1])
sim.initNeighbourSearch(particleType="NRotSphere", gridSpacing=float(sys.argv[5]) if len(sys.argv) > 5 else 2.5, verletDist=0.1)
sim.setSpatialDomain(BoundingBox(Vec3(-5, -5, -5), Vec3(5, 5, 5)))
sim.setTimeStepSize(1.0)
sim.setNumTimeSteps(1)
sim.createParticle(NRotSphere(id=0, posn=Vec3(*x), radius=r, mass=1.0))
if spec is None:
    nodes = [(0, Vec3(-1, 0, -1), 0), (1, Vec3(2, 0, -1), 0), (2, Vec3(-1, 0, 2), 0)]
    faces = [(0, (0, 1, 2), 0)]
else:
    nodes = [(n[0], Vec3(*n[1])) + tuple(n[2:]) for n in spec[0]]
    faces = [tuple(f) for f in spec[1]]
try:
    sim.createTriMesh("m", nodes, faces)
    sim.createInteractionGroup(NRotElasticTriMeshPrms(name="fw", meshName="m", normalK=K))
except Exception as e:
    print("EXC", type(e).__name__, e); sim.exit(); sys.exit(0)
class P(Runnable):
    def __init__(s): Runnable.__init__(s)
    def run(s):
        for q in sim.getParticleList():
            print("F", repr(tuple(q.getVelocity())))
pr = P(); sim.addPostTimeStepRunnable(pr)
sim.run()
