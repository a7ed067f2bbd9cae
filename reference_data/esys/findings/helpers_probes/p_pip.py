from common import *
import esys.lsm as L
for cls in ['ParticleIdPair','ParticleIdPairSet','ParticleIdPairVector','InteractionPrms','MaxTriggerPrms','MeshGapBuildPrms','MeshTagBuildPrms','FieldSaverPrms','ParticleFieldSaverPrms','InteractionFieldSaverPrms','InteractionGroup','BuoyancyPrms']:
    c = getattr(L, cls, None)
    if c is None: print("MISSING", cls); continue
    print("=====", cls, c.__module__, "MRO", [b.__name__ for b in c.__mro__])
    print("  own:", sorted(c.__dict__.keys()))
    print("  doc:", repr(c.__doc__))
    print("  init doc:", repr(c.__init__.__doc__))
    T(cls+"()", vars(L))
    T(cls+"(1,2,3,4,5,6,7,8,9,10,11)", vars(L))
