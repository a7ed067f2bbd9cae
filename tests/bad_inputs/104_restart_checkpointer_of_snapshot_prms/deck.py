# createRestartCheckPointer takes only a RestartCheckPointPrms (ESyS: Boost.Python ArgumentError, then it hangs)
from esys.lsm import *
from esys.lsm.util import *
sim = LsmMpi(numWorkerProcesses=1, mpiDimList=[1, 1, 1])
sim.initNeighbourSearch(particleType="NRotSphere", gridSpacing=2.5, verletDist=0.2)
sim.setTimeStepSize(0.01)
sim.setNumTimeSteps(10)
sim.setSpatialDomain(BoundingBox(Vec3(-20, -20, -10), Vec3(20, 20, 10)))
sim.createParticle(NRotSphere(id=0, posn=Vec3(0, 0, 0), radius=0.5, mass=1.0))
sim.createRestartCheckPointer(CheckPointPrms(fileNamePrefix="x", beginTimeStep=0, endTimeStep=10, timeStepIncr=5))
sim.run()
