# Which particle / interaction field names the savers accept for RotThermalSphere + a thermal law.
# usage: esysparticle savers.py KIND LAW   (KIND: psca | pvec | isca | ivec; LAW: TE | TF)
import sys
from esys.lsm import *
from esys.lsm.util import *
kind = sys.argv[1]; law = sys.argv[2]
names = sys.argv[3].split(",")
sim = LsmMpi(numWorkerProcesses=1, mpiDimList=[1, 1, 1])
sim.initNeighbourSearch(particleType="RotThermalSphere", gridSpacing=2.5e-3, verletDist=2.0e-4)
sim.setSpatialDomain(BoundingBox(Vec3(-0.01, -0.01, -0.01), Vec3(0.01, 0.01, 0.01)))
sim.setTimeStepSize(2.0e-6)
sim.setNumTimeSteps(4)
for (i, x, r, T) in [(0, (-1.0e-3, 0, 0), 1.0e-3, 100.0), (1, (0.55e-3, 0.0, 0), 0.6e-3, 20.0)]:
    p = RotThermalSphere(id=i, posn=Vec3(*x), radius=r, mass=1.0)
    p.setTemperature(T); p.setCp(2.0)
    sim.createParticle(p)
sim.setParticleVelocity(0, Vec3(0.2, 0.0, 0.0))
sim.setParticleAngularVelocity(1, Vec3(0.0, 0.0, 30.0))
if law == "TE":
    sim.createInteractionGroup(RotThermalElasticPrms("pp", 50.0, 1.0))
else:
    sim.createInteractionGroup(RotThermalFrictionPrms("pp", 50.0, 0.3, 0.3, 40.0, 1.0))
for n in names:
    fn = "f_" + n + ".dat"
    try:
        if kind == "psca":
            sim.createFieldSaver(ParticleScalarFieldSaverPrms(fieldName=n, fileName=fn, fileFormat="RAW_SERIES", beginTimeStep=0, endTimeStep=4, timeStepIncr=1))
        elif kind == "pvec":
            sim.createFieldSaver(ParticleVectorFieldSaverPrms(fieldName=n, fileName=fn, fileFormat="RAW_SERIES", beginTimeStep=0, endTimeStep=4, timeStepIncr=1))
        elif kind == "isca":
            sim.createFieldSaver(InteractionScalarFieldSaverPrms(interactionName="pp", fieldName=n, fileName=fn, fileFormat="SUM", beginTimeStep=0, endTimeStep=4, timeStepIncr=1))
        elif kind == "ivec":
            sim.createFieldSaver(InteractionVectorFieldSaverPrms(interactionName="pp", fieldName=n, fileName="f_" + n, fileFormat="RAW_WITH_ID", beginTimeStep=0, endTimeStep=4, timeStepIncr=1))
        print("CREATED", n)
    except Exception as e:
        print("EXC", n, type(e).__name__, e)
sim.run()
print("DONE")
