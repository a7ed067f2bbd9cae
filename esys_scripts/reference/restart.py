# Restart from a RestartCheckPointPrms checkpoint (sim.loadCheckPoint), against an uninterrupted run.
# RotSpheres (plus a few non-dynamic ones) thrown onto a floor wall under gravity, pushed by a side
# wall that a Runnable moves; RotFriction contacts, linear and rotational viscous damping.
# usage: esysparticle restart.py MODE [LAYOUT]
#   full      run steps 0..N, writing a restart checkpoint (Precision=17) "rs17_t=<t>_*.txt" at N/2 and N
#   full12    the same run, its restart checkpoint at Precision=12 ("rs12"): ESyS keeps only the last
#             restart checkpointer a deck creates (measured), so each precision needs its own run
#   perturb   as full, with every particle moved by 1e-18 m (the chaos floor)
#   resume    load rs17_t=N/2 (copied beside the deck) and run to N with the same savers, writing
#             "end17" at N
#   resume12  the same from rs12_t=N/2
# A resumed run's savers start afresh: their first row/file is the loaded state at N/2 (written by
# run() before the first step, like t=0 in a full run; interaction and wall fields are 0 there, no
# step has computed them yet), per-save files are numbered from 0 again (pos.0.dat = step N/2), and
# the snapshot written then is named snap_t=0. Writing a restart checkpoint forces a neighbour-table
# rebuild in ESyS (oldpos := pos), so the full run must write one at N/2 to be comparable.
import sys
from esys.lsm import *
from esys.lsm.util import *

mode = sys.argv[1] if len(sys.argv) > 1 else "full"
layout = sys.argv[2] if len(sys.argv) > 2 else "1"
dims = [int(v) for v in layout.split("x")] if "x" in layout else [int(layout), 1, 1]
resume = mode.startswith("resume")
sim = LsmMpi(numWorkerProcesses=dims[0] * dims[1] * dims[2], mpiDimList=dims)
sim.initNeighbourSearch(particleType="RotSphere", gridSpacing=2.5e-3, verletDist=2.0e-4)
sim.setSpatialDomain(BoundingBox(Vec3(-0.002, 0.0, -0.002), Vec3(0.018, 0.02, 0.018)))
dt = 1.0e-5
sim.setTimeStepSize(dt)
N = 6000
sim.setNumTimeSteps(N)

if not resume:
    pid = 0
    dx = 1.0e-18 if mode == "perturb" else 0.0
    for i in range(6):
        for j in range(5):
            for k in range(6):
                r = 0.8e-3 + 0.05e-3 * ((i * 7 + j * 3 + k * 5) % 5)
                p = RotSphere(id=pid, posn=Vec3(1.2e-3 + i * 2.1e-3 + dx, 2.3e-3 + j * 2.1e-3, 1.2e-3 + k * 2.1e-3), radius=r, mass=1.0)
                p.setTag(1 + (i + k) % 2)
                sim.createParticle(p)
                pid += 1
    for i in range(5):  # a row of fixed bumps on the floor
        p = RotSphere(id=pid, posn=Vec3(3.4e-3 + i * 2.2e-3, 0.5e-3, 6.7e-3), radius=0.5e-3, mass=1.0)
        p.setTag(3)
        sim.createParticle(p)
        pid += 1
    sim.setParticleDensity(tag=1, mask=-1, Density=2500.0)
    sim.setParticleDensity(tag=2, mask=-1, Density=2700.0)
    sim.setParticleDensity(tag=3, mask=-1, Density=3000.0)
    for q in range(180):
        sim.setParticleVelocity(q, Vec3(0.05 * ((q * 7) % 5 - 2), -0.2 - 0.05 * (q % 3), 0.05 * ((q * 3) % 5 - 2)))
        if q % 4 == 0:
            sim.setParticleAngularVelocity(q, Vec3(0.0, 20.0 * (q % 3 - 1), 10.0))
    sim.setParticleNonDynamic(3)

sim.createInteractionGroup(GravityPrms(name="gravity", acceleration=Vec3(0.0, -9.81, 0.0)))
sim.createInteractionGroup(RotFrictionPrms(name="friction", normalK=1.0e4, dynamicMu=0.4, staticMu=0.6, shearK=0.8e4, scaling=False))
sim.createInteractionGroup(LinDampingPrms(name="damping", viscosity=20.0, maxIterations=100))
sim.createInteractionGroup(RotDampingPrms(name="rotdamping", viscosity=1.0, maxIterations=100))
k_wall = 1.0e4 / (3.141592653589793 * 0.9e-3)
walls = [("floor", Vec3(0.0, 0.0, 0.0), Vec3(0.0, 1.0, 0.0)), ("side", Vec3(-0.5e-3, 0.0, 0.0), Vec3(1.0, 0.0, 0.0)),
         ("right", Vec3(0.0145, 0.0, 0.0), Vec3(-1.0, 0.0, 0.0)), ("front", Vec3(0.0, 0.0, 0.0), Vec3(0.0, 0.0, 1.0)),
         ("rear", Vec3(0.0, 0.0, 0.0145), Vec3(0.0, 0.0, -1.0))]
# The walls must exist before loadCheckPoint: it restores the position of each wall the deck has
# created (by name) and ignores the others.
for name, pos, normal in walls:
    sim.createWall(name=name, posn=pos, normal=normal)


def wall_interactions():
    # Created after loadCheckPoint in a resumed run: a wall interaction group made before it keeps
    # the empty candidate list it was built with (no particles yet) until the next neighbour-table
    # rebuild, so the walls push nothing for the first steps (measured).
    for name, pos, normal in walls:
        sim.createInteractionGroup(NRotElasticWallPrms(name=name + "_int", wallName=name, normalK=k_wall))


if not resume:
    wall_interactions()


class Push(Runnable):
    def __init__(self, sim):
        Runnable.__init__(self)
        self.sim = sim

    def run(self):
        self.sim.moveWallBy("side", Vec3(0.05 * dt, 0.0, 0.0))


push = Push(sim)
sim.addPreTimeStepRunnable(push)

if resume:
    prefix = "rs12" if mode == "resume12" else "rs17"
    header = prefix + "_t=" + str(N // 2) + "_0.txt"
    # Restored from the checkpoint: t, the particles, the RotFriction interactions (Ft, flags) into the
    # group of that type made above (same number and order of such groups, else ESyS aborts), the
    # walls' positions. Not restored: dt, numTimeSteps (the deck's values are used), field savers.
    # The Debian build writes its version line as "ESyS-Particle_2.3.4_bzr_rev. " (no revision
    # number) and its own loadCheckPoint then fails with "Expected BoundingBox, got "; give the
    # line a number first (a no-op on headers that already have one, e.g. esys-rs's).
    text = open(header).read()
    open(header, "w").write(text.replace("_bzr_rev. \n", "_bzr_rev. 0\n"))
    sim.loadCheckPoint(header)
    wall_interactions()
    print("loaded", header, "t =", sim.getTimeStep(), "particles =", sim.getNumParticles())

every = 100
sim.createFieldSaver(ParticleScalarFieldSaverPrms(fieldName="e_kin", fileName="ekin.dat", fileFormat="SUM", beginTimeStep=0, endTimeStep=N, timeStepIncr=every))
sim.createFieldSaver(ParticleVectorFieldSaverPrms(fieldName="position", fileName="pos_sum.dat", fileFormat="SUM", beginTimeStep=0, endTimeStep=N, timeStepIncr=every))
sim.createFieldSaver(ParticleVectorFieldSaverPrms(fieldName="ang_velocity", fileName="angvel_max.dat", fileFormat="MAX", beginTimeStep=0, endTimeStep=N, timeStepIncr=every))
sim.createFieldSaver(ParticleScalarFieldSaverPrms(fieldName="v_abs", fileName="vabs_series.dat", fileFormat="RAW_SERIES", beginTimeStep=0, endTimeStep=N, timeStepIncr=500))
sim.createFieldSaver(InteractionScalarFieldSaverPrms(interactionName="friction", fieldName="count", fileName="count.dat", fileFormat="SUM", beginTimeStep=0, endTimeStep=N, timeStepIncr=every))
sim.createFieldSaver(InteractionScalarFieldSaverPrms(interactionName="friction", fieldName="potential_energy", fileName="epot.dat", fileFormat="SUM", beginTimeStep=0, endTimeStep=N, timeStepIncr=every))
sim.createFieldSaver(InteractionVectorFieldSaverPrms(interactionName="friction", fieldName="force", fileName="f_fric", fileFormat="RAW_WITH_POS_ID", beginTimeStep=0, endTimeStep=N, timeStepIncr=1000))
sim.createFieldSaver(WallVectorFieldSaverPrms(wallName=["floor", "side", "right"], fieldName="Force", fileName="wall_force.dat", fileFormat="RAW_SERIES", beginTimeStep=0, endTimeStep=N, timeStepIncr=every))
sim.createFieldSaver(WallVectorFieldSaverPrms(wallName="side", fieldName="Position", fileName="wall_pos.dat", fileFormat="RAW_SERIES", beginTimeStep=0, endTimeStep=N, timeStepIncr=every))
sim.createFieldSaver(ParticleVectorFieldSaverPrms(fieldName="position", fileName="pos", fileFormat="RAW_WITH_ID", beginTimeStep=0, endTimeStep=N, timeStepIncr=1000))
sim.createCheckPointer(CheckPointPrms(fileNamePrefix="snap", beginTimeStep=0, endTimeStep=N, timeStepIncr=1000))
if mode == "full" or mode == "perturb":
    sim.createRestartCheckPointer(RestartCheckPointPrms(fileNamePrefix="rs17", beginTimeStep=N // 2, endTimeStep=N, timeStepIncr=N // 2, Precision=17))
elif mode == "full12":
    sim.createRestartCheckPointer(RestartCheckPointPrms(fileNamePrefix="rs12", beginTimeStep=N // 2, endTimeStep=N, timeStepIncr=N // 2, Precision=12))
else:
    sim.createRestartCheckPointer(RestartCheckPointPrms(fileNamePrefix="end17", beginTimeStep=N, endTimeStep=N, timeStepIncr=N // 2, Precision=17))
sim.run()
print("done t =", sim.getTimeStep())
