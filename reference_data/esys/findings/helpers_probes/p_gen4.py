from common import *
from esys.lsm.geometry.SphericalGrainGen import ScaledMaxGrainGen, ScaledMinMaxGrainGen, AbsGrainGen
for C,args in [(ScaledMaxGrainGen,(0.5,1.0)),(ScaledMaxGrainGen,(0.5,2.0,False,None,0.2)),(ScaledMaxGrainGen,(0.5,2.0,False,0.05,0.2)), (ScaledMinMaxGrainGen,(0.5,1.0)),(ScaledMinMaxGrainGen,(0.5,2.0,False,(0.2,0.3))), (AbsGrainGen,(0.5,1.0)), (AbsGrainGen,(0.5,1.0,False,0.2,0.4))]:
    try:
        g = C(*args)
        print(C.__name__, args, "getters:", g.getMinGrainRadius(), g.getMaxGrainRadius(), g.getMinParticleRadius(), g.getMaxParticleRadius())
    except Exception as e:
        print(C.__name__, args, "ctor !!", type(e).__name__, e); continue
    try:
        gr = g.getGrain(SimpleSphere(Vec3(0,0,0), 1.0, 3, 2))
        print("  grain n", len(gr))
    except Exception as e:
        print("  getGrain !!", type(e).__name__, e)
