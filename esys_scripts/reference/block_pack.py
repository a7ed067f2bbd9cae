# A deck that packs in the deck, as users write them: a HexagBlock and a CubicBlock of esys.lsm.geometry
# (ids renumbered by the deck, since real ESyS accepts duplicate ids silently but esys-rs does not),
# plus a SimpleSphereCollection of loose spheres, all given to sim.createParticles; the blocks
# settle onto a floor under gravity with RotFriction, then a wall pushes them sideways.
# usage: esysparticle block_pack.py [LAYOUT] [perturb]
#   perturb: translate every block by a further 1e-18 m in x (a few ulps, below the printed precision),
#   to measure how fast such a difference grows in this deck (its chaos floor)
import sys
from esys.lsm import *
from esys.lsm.util import *
from esys.lsm.geometry import *

layout = sys.argv[1] if len(sys.argv) > 1 else "1"
dims = [int(v) for v in layout.split("x")] if "x" in layout else [int(layout), 1, 1]
perturb = len(sys.argv) > 2 and sys.argv[2] == "perturb"
dx = 1.0e-18 if perturb else 0.0
sim = LsmMpi(numWorkerProcesses=dims[0] * dims[1] * dims[2], mpiDimList=dims)
sim.initNeighbourSearch(particleType="RotSphere", gridSpacing=2.5e-3, verletDist=2.0e-4)
sim.setSpatialDomain(BoundingBox(Vec3(-0.002, -0.002, -0.002), Vec3(0.022, 0.018, 0.012)))
sim.setTimeStepSize(1.0e-6)
N = 5000
sim.setNumTimeSteps(N)

hexag = HexagBlock([6, 3, 3], 0.001)
hexag.translate(Vec3(0.001 + dx, 0.0011, 0.001))
cubic = CubicBlock([3, 3, 4], 0.0009, Orientation.XYZ)
cubic.translate(Vec3(0.0145 + dx, 0.001, 0.0011))
loose = SimpleSphereCollection()
for i in range(5):
    loose.create(SimpleSphere(Vec3(0.002 + 0.0025 * i + dx, 0.0105, 0.004), 0.0008 + 0.00005 * i, 0, 2))

spheres = SimpleSphereCollection()
pid = 0
for (block, tag) in [(hexag, 1), (cubic, 2), (loose, 3)]:
    for s in block:
        s.setId(pid)
        s.setTag(tag)
        spheres.create(s)
        pid += 1
print("spheres %d bbox %s %s" % (spheres.getNumSpheres(), spheres.getBBox().getMinPt(), spheres.getBBox().getMaxPt()))
sim.createParticles(spheres)
sim.setParticleDensity(tag=1, mask=-1, Density=2600.0)
sim.setParticleDensity(tag=2, mask=-1, Density=3000.0)
sim.setParticleDensity(tag=3, mask=-1, Density=2000.0)

sim.createInteractionGroup(GravityPrms(name="gravity", acceleration=Vec3(0.0, -9.81, 0.0)))
sim.createInteractionGroup(RotFrictionPrms(name="friction", normalK=2.0e4, dynamicMu=0.4, staticMu=0.5, shearK=1.6e4, scaling=False))
sim.createInteractionGroup(LocalDampingPrms(name="localDamping", viscosity=0.1))
sim.createWall(name="floor", posn=Vec3(0.0, 0.0, 0.0), normal=Vec3(0.0, 1.0, 0.0))
sim.createInteractionGroup(NRotElasticWallPrms(name="floorWall", wallName="floor", normalK=5.0e6))
sim.createWall(name="pusher", posn=Vec3(0.0, 0.0, 0.0), normal=Vec3(1.0, 0.0, 0.0))
sim.createInteractionGroup(NRotElasticWallPrms(name="pusherWall", wallName="pusher", normalK=5.0e6))


class Push(Runnable):
    def __init__(self, sim):
        Runnable.__init__(self)
        self.sim = sim

    def run(self):
        if self.sim.getTimeStep() > 2000:
            self.sim.moveWallBy("pusher", Vec3(0.05 * 1.0e-6, 0.0, 0.0))


push = Push(sim)
sim.addPreTimeStepRunnable(push)

every = 100
sim.createFieldSaver(ParticleScalarFieldSaverPrms(fieldName="e_kin", fileName="ekin.dat", fileFormat="SUM", beginTimeStep=0, endTimeStep=N, timeStepIncr=every))
sim.createFieldSaver(ParticleVectorFieldSaverPrms(fieldName="displacement", fileName="disp_sum.dat", fileFormat="SUM", beginTimeStep=0, endTimeStep=N, timeStepIncr=every))
sim.createFieldSaver(TaggedParticleScalarFieldSaverPrms(fieldName="e_kin", fileName="ekin_loose.dat", fileFormat="SUM", beginTimeStep=0, endTimeStep=N, timeStepIncr=every, tag=3, mask=-1))
sim.createFieldSaver(InteractionScalarFieldSaverPrms(interactionName="friction", fieldName="count", fileName="contacts.dat", fileFormat="SUM", beginTimeStep=0, endTimeStep=N, timeStepIncr=every))
sim.createFieldSaver(WallVectorFieldSaverPrms(wallName=["floor", "pusher"], fieldName="Force", fileName="wall_force.dat", fileFormat="RAW_SERIES", beginTimeStep=0, endTimeStep=N, timeStepIncr=every))
sim.createFieldSaver(ParticleVectorFieldSaverPrms(fieldName="position", fileName="pos", fileFormat="RAW_WITH_ID", beginTimeStep=0, endTimeStep=N, timeStepIncr=2500))
sim.run()
