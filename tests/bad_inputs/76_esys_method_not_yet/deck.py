from esys.lsm import *
from esys.lsm.util import *
sim = LsmMpi(numWorkerProcesses=1, mpiDimList=[1, 1, 1])
p = RotSphere(id=0, posn=Vec3(0, 0, 0), radius=0.5, mass=1.0)
p.setLinearVelocity(Vec3(1.0, 0.0, 0.0))
