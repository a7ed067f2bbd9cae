from common import *
import esys.lsm.geometry as G
for n in ['RndGrainGen','GrainRndPackPrms','ParticleRndPackPrms','GougeConfigPrms','GougeConfig','GrainRandomBoxPacker','GrainRndBoxPacker','Orientation']:
    C = getattr(G, n)
    print("=====", n, "MRO", [b.__name__ for b in C.__mro__])
    print("  doc:", repr(C.__doc__))
    for m in sorted(C.__dict__):
        if not m.startswith('__') or m in ('__init__',):
            try: d = getattr(C, m).__doc__
            except Exception as e: d = e
            if callable(getattr(C,m)): print("   %s doc: %r" % (m, d))
    T(n+"()", vars(G))
    T(n+"(*([1]*15))", vars(G))
