# Particles draining through a small hopper: two inclined planes of triangles (createTriMesh from Python
# lists, NRotElasticTriMesh k = normalK*R) leaving a slit at y = 0, closed in z by two elastic walls;
# RotFriction between particles, gravity, savers incl. the triangle force saver (RAW, the only format
# that writes) and translateMeshBy / moveSingleMeshNodeBy (the hopper is lowered a little from a Runnable).
# Front side of a triangle (nodes P0,P1,P2 as listed) = side of (P2-P0)x(P1-P0) (measured).
# usage: esysparticle mesh_hopper.py [LAYOUT] [perturb]
#   perturb: move every particle by 1e-18 m in x, to measure this deck's chaos floor
import sys
from esys.lsm import *
from esys.lsm.util import *

layout = sys.argv[1] if len(sys.argv) > 1 else "1"
dims = [int(v) for v in layout.split("x")] if "x" in layout else [int(layout), 1, 1]
perturb = len(sys.argv) > 2 and sys.argv[2] == "perturb"
sim = LsmMpi(numWorkerProcesses=dims[0] * dims[1] * dims[2], mpiDimList=dims)
sim.initNeighbourSearch(particleType="RotSphere", gridSpacing=2.5e-3, verletDist=2.0e-4)
sim.setSpatialDomain(BoundingBox(Vec3(-0.008, -0.008, -0.001), Vec3(0.008, 0.014, 0.007)))
sim.setTimeStepSize(1.0e-5)
N = 5000
sim.setNumTimeSteps(N)

# hopper: left plane from (-1.7e-3, 0) up to (-7e-3, 5e-3), right plane mirrored; z from 0 to 6e-3
W = 6.0e-3
nodes = [(0, Vec3(-1.7e-3, 0.0, 0.0)), (1, Vec3(-7.0e-3, 5.0e-3, 0.0)), (2, Vec3(-1.7e-3, 0.0, W)), (3, Vec3(-7.0e-3, 5.0e-3, W)),
         (4, Vec3(1.7e-3, 0.0, 0.0)), (5, Vec3(7.0e-3, 5.0e-3, 0.0)), (6, Vec3(1.7e-3, 0.0, W)), (7, Vec3(7.0e-3, 5.0e-3, W)),
         (8, Vec3(-1.7e-3, 0.0, 0.5 * W), 3)]
# left plane: front side must face +x/+y (towards the particles): faces listed so (P2-P0)x(P1-P0) points there
faces = [(0, (0, 8, 1)), (1, (8, 3, 1)), (2, (8, 2, 3)),
         (3, (4, 5, 6), 2), (4, (5, 7, 6), 2)]
sim.createTriMesh("hopper", nodes, faces)
sim.createInteractionGroup(NRotElasticTriMeshPrms(name="hopperMesh", meshName="hopper", normalK=1.0e6))
sim.createWall(name="back", posn=Vec3(0.0, 0.0, 0.0), normal=Vec3(0.0, 0.0, 1.0))
sim.createWall(name="front", posn=Vec3(0.0, 0.0, W), normal=Vec3(0.0, 0.0, -1.0))
sim.createInteractionGroup(NRotElasticWallPrms(name="backWall", wallName="back", normalK=3.0e5))
sim.createInteractionGroup(NRotElasticWallPrms(name="frontWall", wallName="front", normalK=3.0e5))

pid = 0
for j in range(4):
    for i in range(5):
        for k in range(2):
            r = 0.75e-3 + 0.05e-3 * ((i * 3 + j * 5 + k * 7) % 4)
            dx = 1.0e-18 if perturb else 0.0
            x = Vec3(-4.4e-3 + i * 2.1e-3 + 0.2e-3 * (j % 2) + dx, 4.0e-3 + j * 2.0e-3, 1.4e-3 + k * 3.0e-3 + 0.1e-3 * (i % 2))
            p = RotSphere(id=pid, posn=x, radius=r, mass=1.0)
            p.setTag(1)
            p.setLinearVelocity(Vec3(0.0, -0.05, 0.0))
            sim.createParticle(p)
            pid += 1
sim.setParticleDensity(tag=1, mask=-1, Density=2650.0)
sim.createInteractionGroup(GravityPrms(name="gravity", acceleration=Vec3(0.0, -9.81, 0.0)))
sim.createInteractionGroup(RotFrictionPrms(name="friction", normalK=1.0e3, dynamicMu=0.3, staticMu=0.3, shearK=0.8e3, scaling=False))
sim.createInteractionGroup(LinDampingPrms(name="damp", viscosity=10.0, maxIterations=100))


class Shake(Runnable):
    # lowers the whole hopper by 1e-7 m per step during steps 1001..2000 and moves node 8 a little
    def __init__(self, sim):
        Runnable.__init__(self)
        self.sim = sim

    def run(self):
        t = self.sim.getTimeStep()
        if 1000 < t <= 2000:
            self.sim.translateMeshBy("hopper", Vec3(0.0, -1.0e-7, 0.0))
        if t == 3000:
            self.sim.moveSingleMeshNodeBy("hopper", 8, Vec3(-1.0e-5, 0.0, 0.0))


shake = Shake(sim)
sim.addPreTimeStepRunnable(shake)

every = 250
sim.createFieldSaver(ParticleScalarFieldSaverPrms(fieldName="e_kin", fileName="ekin.dat", fileFormat="SUM", beginTimeStep=0, endTimeStep=N, timeStepIncr=every))
sim.createFieldSaver(ParticleVectorFieldSaverPrms(fieldName="velocity", fileName="vel_sum.dat", fileFormat="SUM", beginTimeStep=0, endTimeStep=N, timeStepIncr=every))
sim.createFieldSaver(InteractionScalarFieldSaverPrms(interactionName="friction", fieldName="count", fileName="count.dat", fileFormat="SUM", beginTimeStep=0, endTimeStep=N, timeStepIncr=every))
sim.createFieldSaver(WallVectorFieldSaverPrms(wallName=("back", "front"), fieldName="Force", fileName="wall_force.dat", fileFormat="RAW_SERIES", beginTimeStep=0, endTimeStep=N, timeStepIncr=every))
sim.createFieldSaver(ParticleVectorFieldSaverPrms(fieldName="position", fileName="pos", fileFormat="RAW_WITH_ID", beginTimeStep=0, endTimeStep=N, timeStepIncr=1000))
sim.addVectorTriangleSaveField(TriangleVectorFieldSaverPrms(meshName="hopper", fieldName="force", fileName="tri_force", fileFormat="RAW", beginTimeStep=0, endTimeStep=N, timeStepIncr=500))
sim.addScalarTriangleSaveField(TriangleScalarFieldSaverPrms(meshName="hopper", fieldName="pressure", fileName="tri_pressure", fileFormat="RAW", beginTimeStep=0, endTimeStep=N, timeStepIncr=500))
sim.run()
