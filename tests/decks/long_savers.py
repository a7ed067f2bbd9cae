# A long run with several series savers every step and the energy budget, for the data-safety
# tests. Modes (argv[1]): long (10^8 steps, to be interrupted), short (200 steps), fail (200
# steps, then an error after the completed run()).
import sys
from esys.lsm import *
import esys.lsm as lsm
from esys.lsm.util import *

mode = sys.argv[1] if len(sys.argv) > 1 else "long"
sim = LsmMpi(numWorkerProcesses=1, mpiDimList=[1, 1, 1])
sim.initNeighbourSearch(particleType="RotSphere", gridSpacing=2.5e-3, verletDist=2.0e-4)
sim.setSpatialDomain(BoundingBox(Vec3(-0.01, -0.01, -0.01), Vec3(0.01, 0.01, 0.01)))
sim.setTimeStepSize(1.0e-6)
N = 100000000 if mode == "long" else 200
sim.setNumTimeSteps(N)
for i in range(27):
    p = RotSphere(id=i, posn=Vec3(-6e-3 + 6e-3 * (i % 3), -6e-3 + 6e-3 * ((i // 3) % 3), -6e-3 + 6e-3 * (i // 9)), radius=1.0e-3, mass=1.0)
    p.setTag(1)
    sim.createParticle(p)
sim.setParticleDensity(tag=1, mask=-1, Density=2650.0)
sim.setParticleVelocity(0, Vec3(1.0e-3, 0.0, 0.0))
sim.createInteractionGroup(RotFrictionPrms(name="pp", normalK=50.0, dynamicMu=0.3, staticMu=0.3, shearK=40.0, scaling=False))
sim.createFieldSaver(ParticleScalarFieldSaverPrms(fieldName="e_kin", fileName="ekin.dat", fileFormat="SUM", beginTimeStep=0, endTimeStep=N, timeStepIncr=1))
sim.createFieldSaver(ParticleVectorFieldSaverPrms(fieldName="velocity", fileName="vel.dat", fileFormat="RAW_SERIES", beginTimeStep=0, endTimeStep=N, timeStepIncr=1))
sim.createFieldSaver(ParticleVectorFieldSaverPrms(fieldName="position", fileName="pos_max.dat", fileFormat="MAX", beginTimeStep=0, endTimeStep=N, timeStepIncr=1))
if hasattr(lsm, "EnergyBudgetSaverPrms"):
    sim.createFieldSaver(EnergyBudgetSaverPrms(fileName="energy.csv", beginTimeStep=0, endTimeStep=N, timeStepIncr=1))
sim.run()
if mode == "fail":
    print(undefined_after_run)
