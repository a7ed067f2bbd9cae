# A frictional block of 8 spheres slides over a fixed layer of spheres that rests on an elastic
# floor wall, under gravity, and comes to rest by Coulomb friction. RotFriction between the block
# and the layer and inside the block; an elastic back wall stops nothing (it is behind the block);
# wall forces and positions are saved.
# usage: esysparticle block_slide.py [LAYOUT]
import sys
from esys.lsm import *
from esys.lsm.util import *

layout = sys.argv[1] if len(sys.argv) > 1 else "1"
# worker layout: N (N workers along x) or AxBxC; esys-rs runs any layout as one process
dims = [int(v) for v in layout.split("x")] if "x" in layout else [int(layout), 1, 1]
sim = LsmMpi(numWorkerProcesses=dims[0] * dims[1] * dims[2], mpiDimList=dims)
sim.initNeighbourSearch(particleType="RotSphere", gridSpacing=0.0025, verletDist=0.0002)
sim.setSpatialDomain(BoundingBox(Vec3(-0.005, -0.004, -0.005), Vec3(0.035, 0.012, 0.005)))
sim.setTimeStepSize(1.0e-6)
N = 12000
sim.setNumTimeSteps(N)

r = 0.001
pid = 0
# the fixed layer: a row of touching spheres along x, two rows in z
for i in range(16):
    for k in range(2):
        p = RotSphere(id=pid, posn=Vec3(i * 2 * r, 0.0, (k - 0.5) * 2 * r), radius=r, mass=1.0)
        p.setTag(1)
        sim.createParticle(p)
        pid += 1
# the block: 2 x 2 x 2 spheres sitting on the layer, slightly overlapping it
for i in range(2):
    for j in range(2):
        for k in range(2):
            p = RotSphere(id=pid, posn=Vec3(0.003 + i * 2 * r, 1.98 * r + j * 2 * r, (k - 0.5) * 2 * r), radius=r, mass=1.0)
            p.setTag(2)
            sim.createParticle(p)
            pid += 1

sim.setParticleDensity(tag=1, mask=-1, Density=2650.0)
sim.setParticleDensity(tag=2, mask=-1, Density=2650.0)
sim.setParticleNonDynamic(1)
sim.setTaggedParticleVelocity(2, Vec3(0.3, 0.0, 0.0))

sim.createInteractionGroup(GravityPrms(name="gravity", acceleration=Vec3(0.0, -9.81, 0.0)))
sim.createInteractionGroup(RotFrictionPrms(name="friction", normalK=3.0e4, dynamicMu=0.4, staticMu=0.4, shearK=2.4e4, scaling=False))
sim.createWall(name="floor", posn=Vec3(0.0, -r, 0.0), normal=Vec3(0.0, 1.0, 0.0))
sim.createInteractionGroup(NRotElasticWallPrms(name="floorWall", wallName="floor", normalK=1.0e7))
sim.createWall(name="back", posn=Vec3(-r, 0.0, 0.0), normal=Vec3(1.0, 0.0, 0.0))
sim.createInteractionGroup(NRotElasticWallPrms(name="backWall", wallName="back", normalK=1.0e7))

every = 200
sim.createFieldSaver(TaggedParticleVectorFieldSaverPrms(fieldName="velocity", fileName="block_vel_sum.dat", fileFormat="SUM", beginTimeStep=0, endTimeStep=N, timeStepIncr=every, tag=2, mask=-1))
sim.createFieldSaver(TaggedParticleVectorFieldSaverPrms(fieldName="position", fileName="block_pos_sum.dat", fileFormat="SUM", beginTimeStep=0, endTimeStep=N, timeStepIncr=every, tag=2, mask=-1))
sim.createFieldSaver(ParticleScalarFieldSaverPrms(fieldName="e_kin", fileName="ekin.dat", fileFormat="SUM", beginTimeStep=0, endTimeStep=N, timeStepIncr=every))
sim.createFieldSaver(ParticleScalarFieldSaverPrms(fieldName="e_kin", fileName="ekin_max.dat", fileFormat="MAX", beginTimeStep=0, endTimeStep=N, timeStepIncr=every))
sim.createFieldSaver(InteractionScalarFieldSaverPrms(interactionName="friction", fieldName="count", fileName="contacts.dat", fileFormat="SUM", beginTimeStep=0, endTimeStep=N, timeStepIncr=every))
sim.createFieldSaver(InteractionScalarFieldSaverPrms(interactionName="friction", fieldName="potential_energy", fileName="epot.dat", fileFormat="SUM", beginTimeStep=0, endTimeStep=N, timeStepIncr=every))
sim.createFieldSaver(InteractionScalarFieldSaverPrms(interactionName="friction", fieldName="slipping", fileName="slipping.dat", fileFormat="SUM", beginTimeStep=0, endTimeStep=N, timeStepIncr=every))
sim.createFieldSaver(InteractionScalarFieldSaverPrms(interactionName="friction", fieldName="potential_energy", fileName="epot_pairs", fileFormat="RAW_WITH_POS_ID", beginTimeStep=0, endTimeStep=N, timeStepIncr=4000))
sim.createFieldSaver(WallVectorFieldSaverPrms(wallName=["floor", "back"], fieldName="Force", fileName="wall_force.dat", fileFormat="RAW_SERIES", beginTimeStep=0, endTimeStep=N, timeStepIncr=every))
sim.createFieldSaver(WallVectorFieldSaverPrms(wallName="floor", fieldName="Position", fileName="wall_pos.dat", fileFormat="RAW_SERIES", beginTimeStep=0, endTimeStep=N, timeStepIncr=4000))
sim.createFieldSaver(ParticleVectorFieldSaverPrms(fieldName="ang_velocity", fileName="angvel", fileFormat="RAW2", beginTimeStep=0, endTimeStep=N, timeStepIncr=4000))
# more formats: DX, and the interaction RAW variants, MAX and vector savers
sim.createFieldSaver(ParticleScalarFieldSaverPrms(fieldName="e_kin", fileName="ekin_dx", fileFormat="DX", beginTimeStep=0, endTimeStep=N, timeStepIncr=6000))
sim.createFieldSaver(ParticleVectorFieldSaverPrms(fieldName="velocity", fileName="vel_dx", fileFormat="DX", beginTimeStep=0, endTimeStep=N, timeStepIncr=6000))
sim.createFieldSaver(ParticleVectorFieldSaverPrms(fieldName="displacement", fileName="disp_series.dat", fileFormat="RAW_SERIES", beginTimeStep=0, endTimeStep=N, timeStepIncr=3000))
sim.createFieldSaver(ParticleVectorFieldSaverPrms(fieldName="force", fileName="force_max.dat", fileFormat="MAX", beginTimeStep=0, endTimeStep=N, timeStepIncr=every))
for fmt in ["RAW", "RAW2", "RAW_WITH_ID"]:
    sim.createFieldSaver(InteractionScalarFieldSaverPrms(interactionName="friction", fieldName="count", fileName="count_" + fmt, fileFormat=fmt, beginTimeStep=1, endTimeStep=N, timeStepIncr=4000))
sim.createFieldSaver(InteractionScalarFieldSaverPrms(interactionName="friction", fieldName="sticking", fileName="sticking.dat", fileFormat="SUM", beginTimeStep=0, endTimeStep=N, timeStepIncr=every))
sim.createFieldSaver(InteractionScalarFieldSaverPrms(interactionName="friction", fieldName="dissipated_energy", fileName="ediss.dat", fileFormat="SUM", beginTimeStep=0, endTimeStep=N, timeStepIncr=every))
for fmt in ["RAW2", "RAW_WITH_ID"]:
    sim.createFieldSaver(InteractionVectorFieldSaverPrms(interactionName="friction", fieldName="force", fileName="iforce_" + fmt, fileFormat=fmt, beginTimeStep=1, endTimeStep=N, timeStepIncr=4000))
for field in ["normal_force", "tangential_force"]:
    sim.createFieldSaver(InteractionVectorFieldSaverPrms(interactionName="friction", fieldName=field, fileName=field + "_sum.dat", fileFormat="SUM", beginTimeStep=0, endTimeStep=N, timeStepIncr=every))
sim.run()
