from esys.lsm import *
from esys.lsm.util import *
sim = LsmMpi(numWorkerProcesses=1, mpiDimList=[1, 1, 1])
sim.initNeighbourSearch(particleType="RotSphere", gridSpacing=2.5, verletDist=0.2)
sim.setTimeStepSize(1.0e-4)
sim.setNumTimeSteps(10)
sim.createInteractionGroup(RotFrictionPrms(name="friction", normalK=1.0e5, dynamicMu=0.4, staticMu=0.6, shearK=0.9e5, scaling=False))
sim.createFieldSaver(InteractionScalarFieldSaverPrms(interactionName="friction", fieldName="count", fileName="count.dat", fileFormat="RAW_SERIES", beginTimeStep=0, endTimeStep=10, timeStepIncr=1))
