# In-deck random packing: RandomBoxPacker fills a 3 x 3 x 3 box (ESyS's generator seeded with
# seedDefaultRng), createParticles turns the spheres into RotSpheres (mass r^3 as the packer
# gives it, then a density), and they settle under gravity on a floor wall with RotFriction and
# damping. esys-rs packs the same 118 spheres as ESyS (the lattice bit for bit, the inserted
# spheres to 1e-11, tests/packers.rs; step 0 of `pos` prints equal). The settling then parts from
# ESyS's within 200 steps (1e-5 in e_kin): packed spheres touch with gaps of order 1e-16, and
# whether such a pair starts in contact, which friction remembers, turns on that round-off.
# usage: esysparticle packed_deposit.py [NWORKERS]
import sys
from esys.lsm import *
from esys.lsm.util import *
from esys.lsm.geometry import *

nw = int(sys.argv[1]) if len(sys.argv) > 1 else 1
sim = LsmMpi(numWorkerProcesses=nw, mpiDimList=[nw, 1, 1])
sim.initNeighbourSearch(particleType="RotSphere", gridSpacing=1.2, verletDist=0.1)
sim.setSpatialDomain(BoundingBox(Vec3(-1, -1, -1), Vec3(4, 6, 4)))
sim.setTimeStepSize(2.0e-4)
N = 3000
sim.setNumTimeSteps(N)

seedDefaultRng(5489)
packer = RandomBoxPacker(minRadius=0.2, maxRadius=0.5, cubicPackRadius=0.5, maxInsertFails=100,
                         bBox=BoundingBox(Vec3(0, 0, 0), Vec3(3, 3, 3)), tolerance=1e-3)
packer.generate()
print("packed %d spheres" % packer.getNumSpheres())
sim.createParticles(packer.getSimpleSphereCollection())
sim.setParticleDensity(tag=0, mask=-1, Density=2.0)

sim.createInteractionGroup(GravityPrms(name="gravity", acceleration=Vec3(0.0, -9.81, 0.0)))
sim.createInteractionGroup(RotFrictionPrms(name="friction", normalK=1.0e4, dynamicMu=0.4, staticMu=0.5, shearK=0.8e4, scaling=False))
sim.createWall(name="floor", posn=Vec3(0, 0, 0), normal=Vec3(0, 1, 0))
sim.createInteractionGroup(NRotElasticWallPrms(name="floorWall", wallName="floor", normalK=1.0e4))
sim.createInteractionGroup(LinDampingPrms(name="damp", viscosity=1.0, maxIterations=100))

every = 100
sim.createFieldSaver(ParticleScalarFieldSaverPrms(fieldName="e_kin", fileName="ekin.dat", fileFormat="SUM", beginTimeStep=0, endTimeStep=N, timeStepIncr=every))
sim.createFieldSaver(InteractionScalarFieldSaverPrms(interactionName="friction", fieldName="count", fileName="count.dat", fileFormat="SUM", beginTimeStep=0, endTimeStep=N, timeStepIncr=every))
sim.createFieldSaver(WallVectorFieldSaverPrms(wallName="floor", fieldName="Force", fileName="floor_force.dat", fileFormat="RAW_SERIES", beginTimeStep=0, endTimeStep=N, timeStepIncr=every))
sim.createFieldSaver(ParticleVectorFieldSaverPrms(fieldName="position", fileName="pos", fileFormat="RAW_WITH_ID", beginTimeStep=0, endTimeStep=N, timeStepIncr=1000))
sim.run()
