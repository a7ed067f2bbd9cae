from esys.lsm import *
from esys.lsm.util import *
sim = LsmMpi(numWorkerProcesses=1, mpiDimList=[1, 1, 1])
sim.initNeighbourSearch(particleType="RotSphere", gridSpacing=1.0e-9, verletDist=1.0e-10)
sim.setTimeStepSize(1.0e-4)
sim.setNumTimeSteps(10)
sim.setSpatialDomain(BoundingBox(Vec3(-10, -10, -10), Vec3(10, 10, 10)))
sim.createParticle(RotSphere(id=0, posn=Vec3(0, 0, 0), radius=0.5, mass=1.0))
sim.createParticle(RotSphere(id=1, posn=Vec3(2, 0, 0), radius=0.5, mass=1.0))
sim.createFieldSaver(ParticleScalarFieldSaverPrms(fieldName="e_kin", fileName="ek.dat", fileFormat="SUM", beginTimeStep=0, endTimeStep=10, timeStepIncr=1))
sim.run()
