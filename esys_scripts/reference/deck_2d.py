# A small 2D deck: force2dComputations(True), discs read from a Dimension-2D .geo (mass = rho*pi*r^2 with
# pi = 3.141592654 after setParticleDensity, I = 0.5 m r^2), NRotElastic (2D scaling k = K/(R1+R2)) between tags
# 1-2, RotFriction (no scaling in 2D) for the rest, a floor made of two line segments (readMesh2D of
# deck_2d_floor.msh, NRotElasticLinMesh: k = normalK, unscaled), side walls (2D: k = normalK), gravity.
# usage: esysparticle deck_2d.py [LAYOUT] [perturb]
#   perturb: move every particle by 1e-18 m in x (moveParticleTo), to measure this deck's chaos floor
import sys
from esys.lsm import *
from esys.lsm.util import *

layout = sys.argv[1] if len(sys.argv) > 1 else "1"
dims = [int(v) for v in layout.split("x")] if "x" in layout else [int(layout), 1, 1]
perturb = len(sys.argv) > 2 and sys.argv[2] == "perturb"
sim = LsmMpi(numWorkerProcesses=dims[0] * dims[1] * dims[2], mpiDimList=dims)
sim.initNeighbourSearch(particleType="RotSphere", gridSpacing=2.5e-3, verletDist=2.0e-4)
sim.setSpatialDomain(BoundingBox(Vec3(-0.002, -0.002, -0.0025), Vec3(0.016, 0.014, 0.0025)))
sim.force2dComputations(True)
sim.setTimeStepSize(1.0e-5)
N = 4000
sim.setNumTimeSteps(N)
sim.readGeometry("deck_2d.geo")
if perturb:
    rec = open("deck_2d.geo").read().split("Simple")[1].split("EndParticles")[0].split()
    for k in range(int(rec[0])):
        x, y, z, r, i, t = rec[1 + 6 * k: 7 + 6 * k]
        sim.moveParticleTo(int(i), Vec3(float(x) + 1.0e-18, float(y), float(z)))
sim.setParticleDensity(tag=1, mask=-1, Density=2650.0)
sim.setParticleDensity(tag=2, mask=-1, Density=2000.0)
sim.setParticleVelocity(3, Vec3(0.1, 0.0, 0.05))   # the z part must be dropped in 2D
sim.setParticleAngularVelocity(7, Vec3(0.0, 0.0, 30.0))

sim.createInteractionGroup(GravityPrms(name="gravity", acceleration=Vec3(0.0, -9.81, 0.0)))
sim.createInteractionGroupTagged(NRotElasticPrms(name="elastic12", normalK=2.0e3, scaling=True), 1, -1, 2, -1)
sim.createInteractionGroup(RotFrictionPrms(name="friction", normalK=1.0e3, dynamicMu=0.4, staticMu=0.4, shearK=0.8e3, scaling=True))
sim.createExclusion(interactionName1="elastic12", interactionName2="friction")
sim.readMesh2D(fileName="deck_2d_floor.msh", meshName="floor", tag=0)
sim.createInteractionGroup(NRotElasticLinMeshPrms(name="floorMesh", meshName="floor", normalK=1.0e3))
sim.createWall(name="left", posn=Vec3(0.0, 0.0, 0.0), normal=Vec3(1.0, 0.0, 0.0))
sim.createWall(name="right", posn=Vec3(0.0145, 0.0, 0.0), normal=Vec3(-1.0, 0.0, 0.0))
sim.createInteractionGroup(NRotElasticWallPrms(name="leftWall", wallName="left", normalK=1.0e3))
sim.createInteractionGroup(NRotElasticWallPrms(name="rightWall", wallName="right", normalK=1.0e3))
sim.createInteractionGroup(LinDampingPrms(name="damp", viscosity=10.0, maxIterations=100))

every = 200
sim.createFieldSaver(ParticleScalarFieldSaverPrms(fieldName="e_kin", fileName="ekin.dat", fileFormat="SUM", beginTimeStep=0, endTimeStep=N, timeStepIncr=every))
sim.createFieldSaver(ParticleVectorFieldSaverPrms(fieldName="velocity", fileName="vel_sum.dat", fileFormat="SUM", beginTimeStep=0, endTimeStep=N, timeStepIncr=every))
sim.createFieldSaver(ParticleVectorFieldSaverPrms(fieldName="ang_velocity", fileName="angvel_sum.dat", fileFormat="SUM", beginTimeStep=0, endTimeStep=N, timeStepIncr=every))
sim.createFieldSaver(InteractionScalarFieldSaverPrms(interactionName="friction", fieldName="count", fileName="count.dat", fileFormat="SUM", beginTimeStep=0, endTimeStep=N, timeStepIncr=every))
sim.createFieldSaver(InteractionScalarFieldSaverPrms(interactionName="elastic12", fieldName="potential_energy", fileName="epot12.dat", fileFormat="SUM", beginTimeStep=0, endTimeStep=N, timeStepIncr=every))
sim.createFieldSaver(WallVectorFieldSaverPrms(wallName=("left", "right"), fieldName="Force", fileName="wall_force.dat", fileFormat="RAW_SERIES", beginTimeStep=0, endTimeStep=N, timeStepIncr=every))
sim.createFieldSaver(ParticleScalarFieldSaverPrms(fieldName="e_kin", fileName="ekin_each", fileFormat="RAW_WITH_POS_ID", beginTimeStep=0, endTimeStep=N, timeStepIncr=2000))
sim.createFieldSaver(ParticleVectorFieldSaverPrms(fieldName="position", fileName="pos", fileFormat="RAW_WITH_ID", beginTimeStep=0, endTimeStep=N, timeStepIncr=1000))
sim.run()
