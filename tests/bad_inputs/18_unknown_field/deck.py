from esys.lsm import *
from esys.lsm.util import *
sim = LsmMpi(numWorkerProcesses=1, mpiDimList=[1, 1, 1])
sim.initNeighbourSearch(particleType="RotSphere", gridSpacing=2.5, verletDist=0.2)
sim.setTimeStepSize(1.0e-4)
sim.setNumTimeSteps(10)
sim.createFieldSaver(ParticleScalarFieldSaverPrms(fieldName="e_kinetic", fileName="ek.dat", fileFormat="SUM", beginTimeStep=0, endTimeStep=10, timeStepIncr=1))
