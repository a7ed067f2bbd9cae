from esys.lsm import *
from esys.lsm.util import *
sim = LsmMpi(numWorkerProcesses=1, mpiDimList=[1, 1, 1])
sim.setTimeStepSize(1.0e-4)
sim.setNumTimeSteps(10)
sim.setSpatialDomain(BoundingBox(Vec3(-1, -1, -1), Vec3(1, 1, 1)))
sim.createFieldSaver(ParticleScalarFieldSaverPrms(fieldName="e_kin", fileName="ek.dat", fileFormat="SUM", beginTimeStep=0, endTimeStep=10, timeStepIncr=1))
sim.run()
