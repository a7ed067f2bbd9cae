# Fuzz seed (run): two spheres collide head-on for 300 steps, with field savers.
from esys.lsm import *
from esys.lsm.util import *

sim = LsmMpi(numWorkerProcesses=1, mpiDimList=[1, 1, 1])
sim.initNeighbourSearch(particleType="RotSphere", gridSpacing=2.5e-3, verletDist=2.0e-4)
sim.setSpatialDomain(BoundingBox(Vec3(-0.01, -0.01, -0.01), Vec3(0.01, 0.01, 0.01)))
sim.setTimeStepSize(2.0e-6)
N = 300
sim.setNumTimeSteps(N)
a = RotSphere(id=0, posn=Vec3(-1.2e-3, 0.0, 0.0), radius=1.0e-3, mass=1.0)
b = RotSphere(id=1, posn=Vec3(0.5e-3, 0.5e-3, 0.1e-3), radius=0.6e-3, mass=1.0)
a.setTag(1)
b.setTag(2)
sim.createParticle(a)
sim.createParticle(b)
sim.setParticleDensity(tag=1, mask=-1, Density=2650.0)
sim.setParticleDensity(tag=2, mask=-1, Density=2650.0)
sim.setParticleVelocity(0, Vec3(0.2, 0.0, 0.0))
sim.setParticleVelocity(1, Vec3(-0.1, -0.05, 0.0))
sim.setParticleAngularVelocity(0, Vec3(0.0, 0.0, 30.0))
sim.createInteractionGroup(RotFrictionPrms(name="pp", normalK=50.0, dynamicMu=0.3, staticMu=0.3, shearK=40.0, scaling=False))
every = 10
sim.createFieldSaver(ParticleVectorFieldSaverPrms(fieldName="position", fileName="pos", fileFormat="RAW_WITH_ID", beginTimeStep=0, endTimeStep=N, timeStepIncr=100))
sim.createFieldSaver(ParticleVectorFieldSaverPrms(fieldName="velocity", fileName="vel_series.dat", fileFormat="RAW_SERIES", beginTimeStep=0, endTimeStep=N, timeStepIncr=every))
sim.createFieldSaver(ParticleScalarFieldSaverPrms(fieldName="e_kin", fileName="ekin.dat", fileFormat="SUM", beginTimeStep=0, endTimeStep=N, timeStepIncr=every))
sim.createFieldSaver(InteractionScalarFieldSaverPrms(interactionName="pp", fieldName="potential_energy", fileName="epot.dat", fileFormat="SUM", beginTimeStep=0, endTimeStep=N, timeStepIncr=every))
sim.createFieldSaver(InteractionVectorFieldSaverPrms(interactionName="pp", fieldName="force", fileName="iforce", fileFormat="RAW_WITH_ID", beginTimeStep=0, endTimeStep=N, timeStepIncr=100))
sim.run()
