from common import *
from esys.lsm.geometry.SphericalGrainGen import ScaledMaxGrainGen, ScaledMinMaxGrainGen, AbsGrainGen
for C,args in [(ScaledMaxGrainGen,(1.0,3.0)),(ScaledMaxGrainGen,(2.0,3.0,False,None,0.5)),(ScaledMaxGrainGen,(1.0,3.0,True)),(AbsGrainGen,(1.0,3.0)),(AbsGrainGen,(2.0,5.0)),(AbsGrainGen,(2.0,5.0,False,None,1.0)),(AbsGrainGen,(2.0,5.0,False,0.3,None))]:
    g = C(*args)
    print(C.__name__, args, "minP,maxP:", g.getMinParticleRadius(), g.getMaxParticleRadius())
