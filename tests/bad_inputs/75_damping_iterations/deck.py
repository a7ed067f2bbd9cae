from esys.lsm import *
from esys.lsm.util import *
sim = LsmMpi(numWorkerProcesses=1, mpiDimList=[1, 1, 1])
sim.initNeighbourSearch(particleType="RotSphere", gridSpacing=2.5, verletDist=0.2)
sim.setTimeStepSize(1.0e-4)
sim.setNumTimeSteps(10)
sim.setSpatialDomain(BoundingBox(Vec3(-10, -10, -10), Vec3(10, 10, 10)))
p = RotSphere(id=0, posn=Vec3(0, 0, 0), radius=0.5, mass=1.0)
sim.createParticle(p)
sim.createInteractionGroup(RotDampingPrms(name="spin", viscosity=1.0, maxIterations=10**12))
sim.run()
