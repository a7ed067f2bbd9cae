# Triggered field savers: createFieldSaver(MaxTriggerPrms(on, off, buffer, tail), saverPrms).
# A pre-time-step Runnable gives particle 0 a prescribed speed sequence (and particle 1 a
# smaller one), so the largest speed crosses the trigger's on and off values several times;
# ParticleVectorFieldSaverPrms and TaggedParticleVectorFieldSaverPrms save velocity in SUM, MAX,
# RAW_SERIES and RAW_WITH_ID, and a plain saver saves every step for comparison.
# usage: esysparticle trigger.py [NWORKERS]
import sys
from esys.lsm import *
from esys.lsm.util import *

nw = int(sys.argv[1]) if len(sys.argv) > 1 else 1
sim = LsmMpi(numWorkerProcesses=nw, mpiDimList=[nw, 1, 1])
sim.initNeighbourSearch(particleType="NRotSphere", gridSpacing=2.5, verletDist=0.2)
sim.setSpatialDomain(BoundingBox(Vec3(-10, -10, -10), Vec3(10, 10, 10)))
sim.setTimeStepSize(1.0e-4)
speeds = [0.1, 0.1, 0.1, 0.1, 0.2, 0.3, 0.4, 0.6, 0.7, 0.9, 0.5, 0.3, 0.15, 0.1, 0.1, 0.1, 0.1,
          0.1, 0.1, 0.55, 0.1, 0.1, 0.1, 0.1, 0.1, 0.7, 0.1, 0.6, 0.1, 0.1, 0.1, 0.1, 0.1, 0.25,
          0.5, 0.45, 0.3, 0.25, 0.21, 0.19, 0.1, 0.1, 0.1, 0.1]
N = len(speeds)
sim.setNumTimeSteps(N)
a = NRotSphere(id=0, posn=Vec3(-5, 0, 0), radius=1.0, mass=1.0)
b = NRotSphere(id=1, posn=Vec3(5, 0, 0), radius=1.0, mass=1.0)
b.setTag(2)
sim.createParticle(a)
sim.createParticle(b)


class Speeds(Runnable):
    def __init__(self):
        Runnable.__init__(self)
        self.k = 0

    def run(self):
        v = speeds[self.k]
        sim.setParticleVelocity(0, Vec3(0, v, 0))
        sim.setParticleVelocity(1, Vec3(-0.3 * v, 0, 0.05))
        self.k += 1


# ESyS needs the Runnable kept alive by the deck (a temporary crashes it)
speeds_runnable = Speeds()
sim.addPreTimeStepRunnable(speeds_runnable)
for fmt in ["SUM", "MAX", "RAW_SERIES", "RAW_WITH_ID"]:
    sim.createFieldSaver(MaxTriggerPrms(0.5, 0.2, 3, 2), ParticleVectorFieldSaverPrms(
        fieldName="velocity", fileName="v_" + fmt, fileFormat=fmt, beginTimeStep=0, endTimeStep=N, timeStepIncr=1))
sim.createFieldSaver(MaxTriggerPrms(0.2, 0.1, 1, 0), TaggedParticleVectorFieldSaverPrms(
    fieldName="velocity", fileName="tagged_SUM", fileFormat="SUM", beginTimeStep=0, endTimeStep=N, timeStepIncr=1, tag=2, mask=-1))
sim.createFieldSaver(MaxTriggerPrms(0.45, 0.3, 5, 1), ParticleVectorFieldSaverPrms(
    fieldName="velocity", fileName="every2_RAW_SERIES", fileFormat="RAW_SERIES", beginTimeStep=0, endTimeStep=N, timeStepIncr=2))
sim.createFieldSaver(ParticleVectorFieldSaverPrms(
    fieldName="velocity", fileName="all_velocity", fileFormat="RAW_SERIES", beginTimeStep=0, endTimeStep=N, timeStepIncr=1))
sim.run()
