# Timing deck for the shared bench column (../../shared/bench/CASE.md, "bench" variant): the collapse
# from the settled packing (18336 particles, Kn = 3e5 N/m, dt = 2e-7 s) with no savers and no
# runnables, so that only the engine is timed. Same physics as column.py.
# usage: esys-rs run bench.py [NSTEPS] [LAYOUT] [small]      (real ESyS: np = workers + 1, >= 2 along x)
import sys
import math
from esys.lsm import *
from esys.lsm.util import *

nsteps = int(sys.argv[1]) if len(sys.argv) > 1 else 2000
layout = sys.argv[2] if len(sys.argv) > 2 else "2"
dims = [int(v) for v in layout.split("x")] if "x" in layout else [int(layout), 1, 1]
small = len(sys.argv) > 3 and sys.argv[3] == "small"
geo, Kn, dt, ymax, zmax = ("small_settled.geo", 6.0e3, 1.5e-6, 0.052, 0.155) if small else ("bench_settled.geo", 3.0e5, 2.0e-7, 0.092, 0.305)
sim = LsmMpi(numWorkerProcesses=dims[0] * dims[1] * dims[2], mpiDimList=dims)
sim.initNeighbourSearch(particleType="RotSphere", gridSpacing=2.5e-3, verletDist=2.0e-4)
sim.setTimeStepSize(dt)
sim.setNumTimeSteps(nsteps)
sim.setSpatialDomain(bBox=BoundingBox(Vec3(0.0, -0.005, -0.005), Vec3(0.01, ymax, zmax)), circDimList=[True, False, False])
sim.readGeometry(geo)
sim.setParticleDensity(tag=1, mask=-1, Density=2650.0)
sim.setParticleDensity(tag=2, mask=-1, Density=2650.0)
sim.setParticleNonDynamic(1)
sim.createInteractionGroup(GravityPrms(name="gravity", acceleration=Vec3(0.0, -9.81, 0.0)))
sim.createInteractionGroup(RotFrictionPrms(name="friction", normalK=Kn, dynamicMu=0.5774, staticMu=0.5774, shearK=0.9 * Kn, scaling=False, rigid=False, meanR_scaling=True))
sim.createWall(name="wallA", posn=Vec3(0.0, 0.0, 0.0), normal=Vec3(0.0, 0.0, 1.0))
sim.createInteractionGroup(NRotElasticWallPrms(name="wallA_int", wallName="wallA", normalK=Kn / (math.pi * 0.608e-3)))
print("particles %d steps %d" % (sim.getNumParticles(), nsteps))
sim.run()
