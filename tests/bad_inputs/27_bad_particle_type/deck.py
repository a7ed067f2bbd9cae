from esys.lsm import *
from esys.lsm.util import *
sim = LsmMpi(numWorkerProcesses=1, mpiDimList=[1, 1, 1])
sim.initNeighbourSearch(particleType="RotSphereV1", gridSpacing=2.5, verletDist=0.2)
