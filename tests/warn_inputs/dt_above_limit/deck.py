from esys.lsm import *
from esys.lsm.util import *
sim = LsmMpi(numWorkerProcesses=1, mpiDimList=[1, 1, 1])
sim.initNeighbourSearch(particleType="RotSphere", gridSpacing=2.5, verletDist=0.2)
sim.setSpatialDomain(BoundingBox(Vec3(-2, -2, -2), Vec3(2, 2, 2)))
sim.setTimeStepSize(3.0e-3)
sim.setNumTimeSteps(20)
a = RotSphere(id=0, posn=Vec3(0, 0, 0), radius=0.5, mass=1.0)
b = RotSphere(id=1, posn=Vec3(1.2, 0, 0), radius=0.5, mass=1.0)
sim.createParticle(a)
sim.createParticle(b)
sim.createInteractionGroup(NRotElasticPrms(name="pp", normalK=1.0e6, scaling=False))
sim.createFieldSaver(ParticleScalarFieldSaverPrms(fieldName="e_kin", fileName="ek.dat", fileFormat="SUM", beginTimeStep=0, endTimeStep=20, timeStepIncr=1))
sim.run()
