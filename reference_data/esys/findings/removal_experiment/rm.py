from esys.lsm import *
from esys.lsm.util import *
sim = LsmMpi(numWorkerProcesses=1, mpiDimList=[1,1,1])
sim.initNeighbourSearch(particleType="RotSphere", gridSpacing=3.0e-3, verletDist=2.0e-4)
sim.setSpatialDomain(BoundingBox(Vec3(-0.004, -0.004, -0.004), Vec3(0.014, 0.014, 0.008)))
sim.setTimeStepSize(1.0e-6)
sim.setNumTimeSteps(1500)
specs=[(0, Vec3(0.001,0.005,0.002), Vec3(-10,0,0)), (1, Vec3(0.008,0.005,0.002), Vec3(0,0,10)), (2, Vec3(0.008,0.001,0.002), Vec3(0,-10,0)), (3, Vec3(0.005,0.010,0.002), Vec3(10,0,0)),(4, Vec3(0.005,0.010,-0.001), Vec3(0,0,-10))]
for i,x,v in specs:
    p=RotSphere(i,x,0.5e-3,1.0); p.setLinearVelocity(v); sim.createParticle(p)
class M(Runnable):
    def __init__(self,sim):
        Runnable.__init__(self); self.sim=sim; self.prev={}
        self.out=open("m.txt","w")
    def run(self):
        cur={p.getId():p.getPosn() for p in self.sim.getParticleList()}
        for i in self.prev:
            if i not in cur:
                self.out.write("t %d lost %d last %r %r %r\n"%(self.sim.getTimeStep(), i, self.prev[i][0], self.prev[i][1], self.prev[i][2]))
        self.prev=cur
        if self.sim.getTimeStep()==1500: self.out.close()
m=M(sim); sim.addPostTimeStepRunnable(m)
sim.run()
