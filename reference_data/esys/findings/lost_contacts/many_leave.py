# Probe (2026-12-25): tests/warn_inputs/many_particles_leave/deck.py with a Runnable printing the
# particle count. ESyS drops them at steps 126 136 144 156 168 184 202 224 252 288 336 404;
# esys-rs at 127 135 145 155 169 183 201 225 254 287 335 403 (before lost particles moved without
# damping: ... 252 288 ...). With one or two of the particles both codes agree (127; 127, 135).
# Every subset tried agrees in both codes, and so does the full set created in DESCENDING id
# order (127 135 145 ...): only ESyS's ascending creation (this deck) gives 126 136 144 ...
# Not understood yet (setParticleVelocity(id) right after each createParticle, or ESyS's
# storage order in its rebuild test?).
from esys.lsm import *
from esys.lsm.util import *
sim = LsmMpi(numWorkerProcesses=1, mpiDimList=[1, 1, 1])
sim.initNeighbourSearch(particleType="NRotSphere", gridSpacing=2.5, verletDist=0.2)
sim.setTimeStepSize(0.01)
sim.setNumTimeSteps(450)
sim.setSpatialDomain(BoundingBox(Vec3(-20, -20, -10), Vec3(20, 20, 10)))
for i in range(15):
    sim.createParticle(NRotSphere(id=i, posn=Vec3(2.5 * i - 17.5, 0, 0), radius=0.5, mass=1.0))
    sim.setParticleVelocity(i, Vec3(0, 0, -(1.0 + 0.5 * i)))
sim.createFieldSaver(ParticleScalarFieldSaverPrms(fieldName="e_kin", fileName="ek.dat", fileFormat="SUM", beginTimeStep=0, endTimeStep=450, timeStepIncr=10))
class Count(Runnable):
    def __init__(self):
        Runnable.__init__(self)
        self.last = -1
    def run(self):
        n = sim.getNumParticles()
        if n != self.last:
            print("step %d count %d" % (sim.getTimeStep(), n))
            self.last = n
c = Count()
sim.addPostTimeStepRunnable(c)
sim.run()
