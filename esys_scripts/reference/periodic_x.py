# Periodic-x case: 14 spheres in a box periodic along x move at different speeds, cross x = L
# (re-entering at x = 0) and collide through the periodic boundary. Real ESyS needs >= 2 workers
# along x for this to be periodic at all (with one it silently drops the particles).
# usage: esysparticle periodic_x.py LAYOUT   (LAYOUT >= 2; np = LAYOUT + 1)
import sys
from esys.lsm import *
from esys.lsm.util import *

layout = sys.argv[1] if len(sys.argv) > 1 else "2"
# worker layout: N (N workers along x) or AxBxC; esys-rs runs any layout as one process
dims = [int(v) for v in layout.split("x")] if "x" in layout else [int(layout), 1, 1]
sim = LsmMpi(numWorkerProcesses=dims[0] * dims[1] * dims[2], mpiDimList=dims)
sim.initNeighbourSearch(particleType="RotSphere", gridSpacing=2.5e-3, verletDist=2.0e-4)
sim.setSpatialDomain(bBox=BoundingBox(Vec3(0.0, -0.005, -0.005), Vec3(0.02, 0.005, 0.005)), circDimList=[True, False, False])
sim.setTimeStepSize(2.0e-6)
N = 10000
sim.setNumTimeSteps(N)

pid = 0
for i in range(7):
    for j in range(2):
        r = 0.6e-3 + 0.05e-3 * ((i + 2 * j) % 4)
        p = RotSphere(id=pid, posn=Vec3(1.4e-3 + i * 2.8e-3, (j - 0.5) * 1.9e-3, 0.1e-3 * (i % 3)), radius=r, mass=1.0)
        p.setTag(1 + j)
        sim.createParticle(p)
        pid += 1
sim.setParticleDensity(tag=1, mask=-1, Density=2650.0)
sim.setParticleDensity(tag=2, mask=-1, Density=2650.0)
for i in range(pid):
    sim.setParticleVelocity(i, Vec3(0.4 + 0.35 * ((3 * i) % 5), 0.02 * ((i % 3) - 1), 0.0))

sim.createInteractionGroup(RotFrictionPrms(name="friction", normalK=2.0e4, dynamicMu=0.4, staticMu=0.4, shearK=1.6e4, scaling=False))
every = 250
sim.createFieldSaver(ParticleScalarFieldSaverPrms(fieldName="e_kin", fileName="ekin.dat", fileFormat="SUM", beginTimeStep=0, endTimeStep=N, timeStepIncr=every))
sim.createFieldSaver(ParticleVectorFieldSaverPrms(fieldName="velocity", fileName="vel_series.dat", fileFormat="RAW_SERIES", beginTimeStep=0, endTimeStep=N, timeStepIncr=every))
sim.createFieldSaver(InteractionScalarFieldSaverPrms(interactionName="friction", fieldName="count", fileName="contacts.dat", fileFormat="SUM", beginTimeStep=0, endTimeStep=N, timeStepIncr=every))
sim.createFieldSaver(ParticleVectorFieldSaverPrms(fieldName="position", fileName="pos", fileFormat="RAW_WITH_ID", beginTimeStep=0, endTimeStep=N, timeStepIncr=2500))
sim.createFieldSaver(ParticleVectorFieldSaverPrms(fieldName="displacement", fileName="disp_sum.dat", fileFormat="SUM", beginTimeStep=0, endTimeStep=N, timeStepIncr=every))
# snapshots after particles have wrapped: ESyS writes the initial position as it was and the
# wraps apart as the circular shift (columns 20-22)
sim.createCheckPointer(CheckPointPrms(fileNamePrefix="snap", beginTimeStep=0, endTimeStep=N, timeStepIncr=2500))
sim.run()
