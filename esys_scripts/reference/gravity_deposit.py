# Gravity deposit of 324 spheres read from deposit.geo into a box of five elastic walls, with
# RotFriction contacts and light viscous damping.
# usage: esysparticle gravity_deposit.py [LAYOUT]
import sys
from esys.lsm import *
from esys.lsm.util import *

layout = sys.argv[1] if len(sys.argv) > 1 else "1"
# worker layout: N (N workers along x) or AxBxC; esys-rs runs any layout as one process
dims = [int(v) for v in layout.split("x")] if "x" in layout else [int(layout), 1, 1]
sim = LsmMpi(numWorkerProcesses=dims[0] * dims[1] * dims[2], mpiDimList=dims)
sim.initNeighbourSearch(particleType="RotSphere", gridSpacing=2.5e-3, verletDist=2.0e-4)
sim.setTimeStepSize(2.0e-6)
N = 20000
sim.setNumTimeSteps(N)
sim.readGeometry("deposit.geo")
sim.setParticleDensity(tag=1, mask=-1, Density=2650.0)
sim.setParticleDensity(tag=2, mask=-1, Density=2500.0)

sim.createInteractionGroup(GravityPrms(name="gravity", acceleration=Vec3(0.0, -9.81, 0.0)))
sim.createInteractionGroup(RotFrictionPrms(name="friction", normalK=2.0e4, dynamicMu=0.5, staticMu=0.5, shearK=1.6e4, scaling=False))
sim.createInteractionGroup(LinDampingPrms(name="damping", viscosity=5.0, maxIterations=100))
k_wall = 2.0e4 / (3.141592653589793 * 0.75e-3)
walls = [("floor", Vec3(0, 0, 0), Vec3(0, 1, 0)), ("left", Vec3(0, 0, 0), Vec3(1, 0, 0)), ("right", Vec3(0.02, 0, 0), Vec3(-1, 0, 0)),
         ("front", Vec3(0, 0, 0), Vec3(0, 0, 1)), ("rear", Vec3(0, 0, 0.02), Vec3(0, 0, -1))]
for name, pos, normal in walls:
    sim.createWall(name=name, posn=pos, normal=normal)
    sim.createInteractionGroup(NRotElasticWallPrms(name=name + "_int", wallName=name, normalK=k_wall))

every = 500
sim.createFieldSaver(ParticleScalarFieldSaverPrms(fieldName="e_kin", fileName="ekin.dat", fileFormat="SUM", beginTimeStep=0, endTimeStep=N, timeStepIncr=every))
sim.createFieldSaver(ParticleScalarFieldSaverPrms(fieldName="e_kin_rot", fileName="ekin_rot.dat", fileFormat="SUM", beginTimeStep=0, endTimeStep=N, timeStepIncr=every))
sim.createFieldSaver(ParticleVectorFieldSaverPrms(fieldName="position", fileName="pos_sum.dat", fileFormat="SUM", beginTimeStep=0, endTimeStep=N, timeStepIncr=every))
sim.createFieldSaver(InteractionScalarFieldSaverPrms(interactionName="friction", fieldName="count", fileName="contacts.dat", fileFormat="SUM", beginTimeStep=0, endTimeStep=N, timeStepIncr=every))
sim.createFieldSaver(InteractionScalarFieldSaverPrms(interactionName="friction", fieldName="potential_energy", fileName="epot.dat", fileFormat="SUM", beginTimeStep=0, endTimeStep=N, timeStepIncr=every))
sim.createFieldSaver(WallVectorFieldSaverPrms(wallName=["floor", "left", "right"], fieldName="Force", fileName="wall_force.dat", fileFormat="RAW_SERIES", beginTimeStep=0, endTimeStep=N, timeStepIncr=every))
sim.createFieldSaver(ParticleVectorFieldSaverPrms(fieldName="position", fileName="pos", fileFormat="RAW_WITH_ID", beginTimeStep=0, endTimeStep=N, timeStepIncr=5000))
sim.createFieldSaver(ParticleScalarFieldSaverPrms(fieldName="e_kin", fileName="ekin_pp", fileFormat="RAW_WITH_POS_ID", beginTimeStep=0, endTimeStep=N, timeStepIncr=10000))
sim.createCheckPointer(CheckPointPrms(fileNamePrefix="snap", beginTimeStep=0, endTimeStep=N, timeStepIncr=10000))
sim.run()
