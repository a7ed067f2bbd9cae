from common import *
import esys.lsm.geometry as G
from esys.lsm.geometry.SingleParticleGrainGen import SingleParticleGrainGen as SPG
from esys.lsm.geometry.SphericalGrainGen import ScaledMaxGrainGen, ScaledMinMaxGrainGen, AbsGrainGen
def desc(p): return (p.getId(), str(p.getPos()), round(p.getRad(),6), p.getTag(), round(p.getMass(),6))
sg = SPG(0.5, 1.0)
print("SPG getters:", sg.getMinGrainRadius(), sg.getMaxGrainRadius(), sg.getMinParticleRadius(), sg.getMaxParticleRadius())
gr = sg.getGrain(SimpleSphere(Vec3(1,2,3), 0.8, 5, 7))
print("SPG grain:", type(gr).__name__, gr.getId(), len(gr), [desc(p) for p in gr])
print("SPG doc:", SPG.getGrain.__doc__)
import random; random.seed(0)
for C,args in [(ScaledMaxGrainGen,(0.5,1.0)), (ScaledMinMaxGrainGen,(0.5,1.0)), (AbsGrainGen,(0.5,1.0,False,0.2,0.4))]:
    g = C(*args)
    print(C.__name__, "getters:", g.getMinGrainRadius(), g.getMaxGrainRadius(), g.getMinParticleRadius(), g.getMaxParticleRadius())
    gr = g.getGrain(SimpleSphere(Vec3(0,0,0), 1.0, 3, 2))
    print("  grain:", type(gr).__name__, "id", gr.getId(), "n", len(gr), "first", [desc(p) for p in list(gr)[:2]], "bbox", str(gr.getParticleBBox()))
    print("  __init__ doc:", (C.__init__.__doc__ or '').strip()[:600])
