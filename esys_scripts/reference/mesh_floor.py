# Particles falling onto a floor made of two triangles (readMesh of mesh_floor.msh, NRotElasticTriMesh:
# k = normalK*R, face/edge/vertex contacts), with RotFriction between particles, gravity and savers
# incl. the triangle force saver (the only triangle-saver format that writes is RAW).
# usage: esysparticle mesh_floor.py [LAYOUT] [perturb]
#   perturb: move every particle by 1e-18 m in x (a few ulps, below the printed precision), to measure
#   how fast such a difference grows in this deck (its chaos floor)
import sys
from esys.lsm import *
from esys.lsm.util import *

layout = sys.argv[1] if len(sys.argv) > 1 else "1"
dims = [int(v) for v in layout.split("x")] if "x" in layout else [int(layout), 1, 1]
perturb = len(sys.argv) > 2 and sys.argv[2] == "perturb"
sim = LsmMpi(numWorkerProcesses=dims[0] * dims[1] * dims[2], mpiDimList=dims)
sim.initNeighbourSearch(particleType="RotSphere", gridSpacing=2.5e-3, verletDist=2.0e-4)
sim.setSpatialDomain(BoundingBox(Vec3(-0.003, -0.003, -0.003), Vec3(0.015, 0.02, 0.011)))
sim.setTimeStepSize(1.0e-5)
N = 4000
sim.setNumTimeSteps(N)

pid = 0
for k in range(2):
    for j in range(3):
        for i in range(5):
            r = 0.8e-3 + 0.05e-3 * ((i * 3 + j * 5 + k * 7) % 4)
            dx = 1.0e-18 if perturb else 0.0
            x = Vec3(0.5e-3 + i * 2.3e-3 + 0.3e-3 * (j % 2) + dx, 1.2e-3 + j * 2.2e-3 + 0.1e-3 * i, 1.0e-3 + k * 2.4e-3 + 0.2e-3 * (i % 2))
            p = RotSphere(id=pid, posn=x, radius=r, mass=1.0)
            p.setTag(1)
            p.setLinearVelocity(Vec3(0.02 * ((pid % 3) - 1), -0.1, 0.01 * ((pid % 5) - 2)))
            sim.createParticle(p)
            pid += 1
sim.setParticleDensity(tag=1, mask=-1, Density=2650.0)

sim.createInteractionGroup(GravityPrms(name="gravity", acceleration=Vec3(0.0, -9.81, 0.0)))
sim.createInteractionGroup(RotFrictionPrms(name="friction", normalK=1.0e3, dynamicMu=0.4, staticMu=0.4, shearK=0.8e3, scaling=False))
sim.readMesh(fileName="mesh_floor.msh", meshName="floor", tag=0)
sim.createInteractionGroup(NRotElasticTriMeshPrms(name="floorMesh", meshName="floor", normalK=1.0e6))
sim.createInteractionGroup(LinDampingPrms(name="damp", viscosity=30.0, maxIterations=100))

every = 200
sim.createFieldSaver(ParticleScalarFieldSaverPrms(fieldName="e_kin", fileName="ekin.dat", fileFormat="SUM", beginTimeStep=0, endTimeStep=N, timeStepIncr=every))
sim.createFieldSaver(ParticleVectorFieldSaverPrms(fieldName="velocity", fileName="vel_sum.dat", fileFormat="SUM", beginTimeStep=0, endTimeStep=N, timeStepIncr=every))
sim.createFieldSaver(InteractionScalarFieldSaverPrms(interactionName="friction", fieldName="count", fileName="count.dat", fileFormat="SUM", beginTimeStep=0, endTimeStep=N, timeStepIncr=every))
sim.createFieldSaver(ParticleVectorFieldSaverPrms(fieldName="position", fileName="pos", fileFormat="RAW_WITH_ID", beginTimeStep=0, endTimeStep=N, timeStepIncr=1000))
sim.addVectorTriangleSaveField(TriangleVectorFieldSaverPrms(meshName="floor", fieldName="force", fileName="tri_force", fileFormat="RAW", beginTimeStep=0, endTimeStep=N, timeStepIncr=500))
sim.addScalarTriangleSaveField(TriangleScalarFieldSaverPrms(meshName="floor", fieldName="pressure", fileName="tri_pressure", fileFormat="RAW", beginTimeStep=0, endTimeStep=N, timeStepIncr=500))
sim.run()
