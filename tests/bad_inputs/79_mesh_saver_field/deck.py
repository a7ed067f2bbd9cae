from esys.lsm import *
from esys.lsm.util import *
sim = LsmMpi(numWorkerProcesses=1, mpiDimList=[1, 1, 1])
sim.initNeighbourSearch(particleType="RotSphere", gridSpacing=2.5, verletDist=0.2)
sim.setSpatialDomain(BoundingBox(Vec3(-4, -4, -4), Vec3(4, 4, 4)))
sim.createTriMesh("floor", [(0, Vec3(-3, 0, -3)), (1, Vec3(3, 0, -3)), (2, Vec3(0, 0, 3))], [(0, (0, 1, 2))])
sim.addVectorTriangleSaveField(TriangleVectorFieldSaverPrms(meshName="floor", fieldName="Force", fileName="tri", fileFormat="RAW", beginTimeStep=0, endTimeStep=10, timeStepIncr=1))
