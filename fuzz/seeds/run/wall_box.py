# Fuzz seed (run): eight spheres fall under gravity onto a floor wall, with damping, a wall saver
# and a checkpoint; 400 steps.
from esys.lsm import *
from esys.lsm.util import *

sim = LsmMpi(numWorkerProcesses=1, mpiDimList=[1, 1, 1])
sim.initNeighbourSearch(particleType="RotSphere", gridSpacing=3.0e-3, verletDist=2.0e-4)
sim.setSpatialDomain(BoundingBox(Vec3(-0.002, -0.002, -0.002), Vec3(0.008, 0.010, 0.008)))
sim.setTimeStepSize(1.0e-5)
N = 400
sim.setNumTimeSteps(N)
pid = 0
for i in range(2):
    for j in range(2):
        for k in range(2):
            p = RotSphere(id=pid, posn=Vec3(1.0e-3 + i * 2.0e-3, 1.0e-3 + j * 2.0e-3, 1.0e-3 + k * 2.0e-3), radius=0.9e-3, mass=1.0)
            p.setTag(1)
            sim.createParticle(p)
            pid += 1
sim.setParticleDensity(tag=1, mask=-1, Density=2650.0)
sim.createInteractionGroup(GravityPrms(name="gravity", acceleration=Vec3(0.0, -9.81, 0.0)))
sim.createInteractionGroup(RotFrictionPrms(name="friction", normalK=1.0e4, dynamicMu=0.5, staticMu=0.5, shearK=0.8e4, scaling=False))
sim.createWall(name="floor", posn=Vec3(0.0, 0.0, 0.0), normal=Vec3(0.0, 1.0, 0.0))
sim.createInteractionGroup(NRotElasticWallPrms(name="floorWall", wallName="floor", normalK=5.0e6))
sim.createInteractionGroup(LinDampingPrms(name="damping", viscosity=5.0, maxIterations=100))
sim.createFieldSaver(WallVectorFieldSaverPrms(wallName="floor", fieldName="Force", fileName="wall_force.dat", fileFormat="RAW_SERIES", beginTimeStep=0, endTimeStep=N, timeStepIncr=20))
sim.createFieldSaver(ParticleScalarFieldSaverPrms(fieldName="e_kin", fileName="ekin.dat", fileFormat="SUM", beginTimeStep=0, endTimeStep=N, timeStepIncr=20))
sim.createFieldSaver(InteractionScalarFieldSaverPrms(interactionName="friction", fieldName="count", fileName="contacts.dat", fileFormat="SUM", beginTimeStep=0, endTimeStep=N, timeStepIncr=20))
sim.createCheckPointer(CheckPointPrms(fileNamePrefix="snap", beginTimeStep=0, endTimeStep=N, timeStepIncr=200))
sim.run()
