# 15 particles leave the domain one after another: the first 10 removals are warned one by one,
# the rest summed once at the end of run()
from esys.lsm import *
from esys.lsm.util import *
sim = LsmMpi(numWorkerProcesses=1, mpiDimList=[1, 1, 1])
sim.initNeighbourSearch(particleType="NRotSphere", gridSpacing=2.5, verletDist=0.2)
sim.setTimeStepSize(0.01)
sim.setNumTimeSteps(450)
sim.setSpatialDomain(BoundingBox(Vec3(-20, -20, -10), Vec3(20, 20, 10)))
for i in range(15):
    sim.createParticle(NRotSphere(id=i, posn=Vec3(2.5 * i - 17.5, 0, 0), radius=0.5, mass=1.0))
    sim.setParticleVelocity(i, Vec3(0, 0, -(1.0 + 0.5 * i)))
sim.createFieldSaver(ParticleScalarFieldSaverPrms(fieldName="e_kin", fileName="ek.dat", fileFormat="SUM", beginTimeStep=0, endTimeStep=450, timeStepIncr=10))
sim.run()
