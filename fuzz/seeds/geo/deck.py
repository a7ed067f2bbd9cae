# Fuzz deck for the .geo reader: reads in.geo (the mutated file) and binds one contact law.
from esys.lsm import *
from esys.lsm.util import *

sim = LsmMpi(numWorkerProcesses=1, mpiDimList=[1, 1, 1])
sim.initNeighbourSearch(particleType="RotSphere", gridSpacing=2.5e-3, verletDist=2.0e-4)
sim.setTimeStepSize(1.0e-6)
sim.setNumTimeSteps(10)
sim.readGeometry("in.geo")
sim.createInteractionGroup(RotFrictionPrms(name="pp", normalK=1.0e4, dynamicMu=0.5, staticMu=0.5, shearK=0.8e4, scaling=False))
sim.run()
