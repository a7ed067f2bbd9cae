# e1: readMesh + NRotElasticTriMesh, one particle resting on one triangle (frozen: non-dynamic)
import sys
from esys.lsm import *
from esys.lsm.util import *
mesh = sys.argv[1] if len(sys.argv) > 1 else "floor1.msh"
sim = LsmMpi(numWorkerProcesses=1, mpiDimList=[1, 1, 1])
sim.initNeighbourSearch(particleType="NRotSphere", gridSpacing=2.5, verletDist=0.2)
sim.setSpatialDomain(BoundingBox(Vec3(-5, -5, -5), Vec3(5, 5, 5)))
sim.setTimeStepSize(1e-4)
sim.setNumTimeSteps(3)
p = NRotSphere(id=0, posn=Vec3(0.2, 0.9, 0.3), radius=1.0, mass=1.0)
sim.createParticle(p)
try:
    sim.readMesh(fileName=mesh, meshName="floor", tag=0)
    print("readMesh ok")
    sim.createInteractionGroup(NRotElasticTriMeshPrms(name="fw", meshName="floor", normalK=1000.0))
except Exception as e:
    print("EXC", type(e).__name__, e); sim.exit(); sys.exit(0)
sim.createFieldSaver(ParticleVectorFieldSaverPrms(fieldName="force", fileName="f.dat", fileFormat="RAW_SERIES", beginTimeStep=0, endTimeStep=3, timeStepIncr=1))
sim.createFieldSaver(ParticleVectorFieldSaverPrms(fieldName="position", fileName="x.dat", fileFormat="RAW_SERIES", beginTimeStep=0, endTimeStep=3, timeStepIncr=1))
class P(Runnable):
    def __init__(s): Runnable.__init__(s)
    def run(s):
        for q in sim.getParticleList():
            print("t", sim.getTimeStep(), repr(q.getPosn()[1]), repr(q.getVelocity()[1]))
pr = P(); sim.addPostTimeStepRunnable(pr)
sim.run()
