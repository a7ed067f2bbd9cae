# A deck that exercises more of the esys.lsm surface against real ESyS: tagged interaction groups,
# an exclusion, a removed group, a bonded wall that moves (from a Runnable), DampingPrms/RotDampingPrms/
# RotLocalDampingPrms, NRotElastic between tags, velocity and position setters, and savers of
# several kinds.
# usage: esysparticle api_mix.py [LAYOUT] [perturb]
#   perturb: move every particle by 1e-18 m (a few ulps of its coordinates), a round-off-sized
#   difference, to measure how fast such differences grow in this deck (its chaos floor)
import sys
from esys.lsm import *
from esys.lsm.util import *

layout = sys.argv[1] if len(sys.argv) > 1 else "1"
dims = [int(v) for v in layout.split("x")] if "x" in layout else [int(layout), 1, 1]
perturb = len(sys.argv) > 2 and sys.argv[2] == "perturb"
sim = LsmMpi(numWorkerProcesses=dims[0] * dims[1] * dims[2], mpiDimList=dims)
sim.initNeighbourSearch(particleType="RotSphere", gridSpacing=3.0e-3, verletDist=2.0e-4)
sim.setSpatialDomain(BoundingBox(Vec3(-0.004, -0.004, -0.004), Vec3(0.016, 0.016, 0.008)))
sim.setTimeStepSize(1.0e-6)
N = 6000
sim.setNumTimeSteps(N)

pid = 0
for i in range(4):
    for j in range(4):
        for k in range(2):
            r = 0.9e-3 + 0.04e-3 * ((i * 3 + j * 5 + k) % 4)
            dx = 1.0e-18 if perturb else 0.0
            p = RotSphere(id=pid, posn=Vec3(1.0e-3 + i * 2.0e-3 + dx, 1.0e-3 + j * 2.0e-3, 1.0e-3 + k * 2.0e-3), radius=r, mass=1.0)
            p.setTag(1 + (i + j) % 3)
            sim.createParticle(p)
            pid += 1
for t in [1, 2, 3]:
    sim.setParticleDensity(tag=t, mask=-1, Density=2000.0 + 300.0 * t)
sim.setParticleVelocity(5, Vec3(0.1, 0.0, 0.0))
sim.setParticleAngularVelocity(9, Vec3(0.0, 0.0, 40.0))
sim.setTaggedParticleVelocity(3, Vec3(0.0, -0.05, 0.02))
sim.moveParticleTo(31, Vec3(7.05e-3, 7.0e-3, 3.0e-3))
sim.moveTaggedParticlesBy(2, Vec3(0.0, 0.0, 1.0e-5))

sim.createInteractionGroup(GravityPrms(name="gravity", acceleration=Vec3(0.0, -9.81, 0.0)))
sim.createInteractionGroupTagged(RotFrictionPrms(name="fric12", normalK=1.0e4, dynamicMu=0.4, staticMu=0.5, shearK=0.8e4, scaling=False), 1, -1, 2, -1)
sim.createInteractionGroupTagged(RotElasticPrms(name="elastic13", normalK=2.0e7), 1, -1, 3, -1)
sim.createInteractionGroup(RotFrictionPrms(name="fric_all", normalK=0.8e4, dynamicMu=0.3, staticMu=0.3, shearK=0.6e4, scaling=False))
sim.createExclusion(interactionName1="fric12", interactionName2="fric_all")
sim.createExclusion(interactionName1="elastic13", interactionName2="fric_all")
sim.createInteractionGroup(NRotElasticPrms(name="to_remove", normalK=1.0e4, scaling=False))
sim.removeInteractionGroup("to_remove")
sim.createInteractionGroup(DampingPrms(type="Damping", name="visc", viscosity=2.0, maxIterations=50))
sim.createInteractionGroup(RotDampingPrms(name="rotvisc", viscosity=3.0))
sim.createInteractionGroup(RotLocalDampingPrms(name="rotlocal", viscosity=0.05))
sim.createWall(name="floor", posn=Vec3(0.0, 0.0, 0.0), normal=Vec3(0.0, 1.0, 0.0))
sim.createInteractionGroup(NRotBondedWallPrms(name="floorBond", wallName="floor", normalK=1.0e6, particleTag=1))
sim.createWall(name="side", posn=Vec3(0.0, 0.0, 0.0), normal=Vec3(1.0, 0.0, 0.0))
sim.createInteractionGroupTagged(NRotElasticWallPrms(name="sideWall", wallName="side", normalK=5.0e6), 2, -1)
# (ESyS 2.3.5 hangs on setVelocityOfWall for such a wall, measured; move it from a Runnable instead)


class Lift(Runnable):
    def __init__(self, sim):
        Runnable.__init__(self)
        self.sim = sim

    def run(self):
        self.sim.moveWallBy("floor", Vec3(0.0, 0.02 * 1.0e-6, 0.0))


lift = Lift(sim)
sim.addPreTimeStepRunnable(lift)

every = 250
sim.createFieldSaver(ParticleScalarFieldSaverPrms(fieldName="e_kin", fileName="ekin.dat", fileFormat="SUM", beginTimeStep=0, endTimeStep=N, timeStepIncr=every))
sim.createFieldSaver(ParticleScalarFieldSaverPrms(fieldName="v_abs", fileName="vabs_max.dat", fileFormat="MAX", beginTimeStep=0, endTimeStep=N, timeStepIncr=every))
sim.createFieldSaver(TaggedParticleVectorFieldSaverPrms(fieldName="displacement", fileName="disp_tag3.dat", fileFormat="SUM", beginTimeStep=0, endTimeStep=N, timeStepIncr=every, tag=3, mask=-1))
sim.createFieldSaver(ParticleVectorFieldSaverPrms(fieldName="ang_velocity", fileName="angvel_max.dat", fileFormat="MAX", beginTimeStep=0, endTimeStep=N, timeStepIncr=every))
sim.createFieldSaver(InteractionScalarFieldSaverPrms(interactionName="fric12", fieldName="count", fileName="count12.dat", fileFormat="SUM", beginTimeStep=0, endTimeStep=N, timeStepIncr=every))
sim.createFieldSaver(InteractionScalarFieldSaverPrms(interactionName="fric_all", fieldName="count", fileName="count_all.dat", fileFormat="SUM", beginTimeStep=0, endTimeStep=N, timeStepIncr=every))
sim.createFieldSaver(InteractionScalarFieldSaverPrms(interactionName="elastic13", fieldName="potential_energy", fileName="epot13.dat", fileFormat="SUM", beginTimeStep=0, endTimeStep=N, timeStepIncr=every))
sim.createFieldSaver(InteractionVectorFieldSaverPrms(interactionName="fric_all", fieldName="force", fileName="f_all", fileFormat="RAW_WITH_POS_ID", beginTimeStep=0, endTimeStep=N, timeStepIncr=2000))
sim.createFieldSaver(WallVectorFieldSaverPrms(wallName=("floor", "side"), fieldName="Force", fileName="wall_force.dat", fileFormat="RAW_SERIES", beginTimeStep=0, endTimeStep=N, timeStepIncr=every))
sim.createFieldSaver(WallVectorFieldSaverPrms(wallName="floor", fieldName="Position", fileName="wall_pos.dat", fileFormat="RAW_SERIES", beginTimeStep=0, endTimeStep=N, timeStepIncr=every))
sim.createFieldSaver(ParticleVectorFieldSaverPrms(fieldName="position", fileName="pos", fileFormat="RAW_WITH_ID", beginTimeStep=0, endTimeStep=N, timeStepIncr=2000))
sim.run()
