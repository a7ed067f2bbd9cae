# RollingFrictionPrms with beta = eta = 0 and no damping must be RotFrictionPrms bit for bit:
# the settled column of the shared case collapsing for a few thousand steps, saved at full
# precision. usage: rolling_vs_rotfriction.py rot|rolling
import sys
from esys.lsm import *
from esys.lsm.util import *

law = sys.argv[1]
Kn = 6.0e3
sim = LsmMpi(numWorkerProcesses=2, mpiDimList=[2, 1, 1])
sim.initNeighbourSearch(particleType="RotSphere", gridSpacing=2.5e-3, verletDist=2.0e-4)
sim.setTimeStepSize(1.5e-6)
sim.setNumTimeSteps(3000)
sim.setSpatialDomain(bBox=BoundingBox(Vec3(0.0, -0.005, -0.005), Vec3(0.01, 0.052, 0.155)), circDimList=[True, False, False])
sim.readGeometry("small_settled.geo")
sim.setParticleDensity(tag=1, mask=-1, Density=2650.0)
sim.setParticleDensity(tag=2, mask=-1, Density=2650.0)
sim.setParticleNonDynamic(1)
sim.createInteractionGroup(GravityPrms(name="gravity", acceleration=Vec3(0.0, -9.81, 0.0)))
if law == "rot":
    sim.createInteractionGroup(RotFrictionPrms(name="friction", normalK=Kn, dynamicMu=0.5774, staticMu=0.5774, shearK=0.9 * Kn, scaling=False))
else:
    sim.createInteractionGroup(RollingFrictionPrms(name="friction", normalK=Kn, dynamicMu=0.5774, staticMu=0.5774, shearK=0.9 * Kn, beta=0.0, eta=0.0))
sim.createWall(name="wallA", posn=Vec3(0.0, 0.0, 0.0), normal=Vec3(0.0, 0.0, 1.0))
sim.createInteractionGroup(NRotElasticWallPrms(name="wallA_int", wallName="wallA", normalK=Kn / (3.14159 * 0.608e-3)))
sim.createCheckPointer(RestartCheckPointPrms(fileNamePrefix="snap", beginTimeStep=3000, endTimeStep=3000, timeStepIncr=1000, Precision=17))
sim.run()
