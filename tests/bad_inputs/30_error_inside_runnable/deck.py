from esys.lsm import *
from esys.lsm.util import *
sim = LsmMpi(numWorkerProcesses=1, mpiDimList=[1, 1, 1])
sim.initNeighbourSearch(particleType="RotSphere", gridSpacing=2.5, verletDist=0.2)
sim.setTimeStepSize(1.0e-4)
sim.setNumTimeSteps(10)
sim.setSpatialDomain(BoundingBox(Vec3(-1, -1, -1), Vec3(1, 1, 1)))
sim.createFieldSaver(ParticleScalarFieldSaverPrms(fieldName="e_kin", fileName="ek.dat", fileFormat="SUM", beginTimeStep=0, endTimeStep=10, timeStepIncr=1))
class Mon(Runnable):
    def __init__(self):
        Runnable.__init__(self)
    def run(self):
        if sim.getTimeStep() == 5:
            print(sim.getParticleList()[0].getPosn())
m = Mon()
sim.addPostTimeStepRunnable(m)
sim.run()
