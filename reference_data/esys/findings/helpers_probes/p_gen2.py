from common import *
import esys.lsm.geometry as G
O = Orientation
T("O.names"); T("O.values")
for k in ['DEFAULT','XYZ','XZY','YXZ','YZX','ZXY','ZYX']:
    v = getattr(O,k); print(k, repr(v), str(v), int(v), v.name if hasattr(v,'name') else None)
T("O(3)"); T("O(17)"); T("O.XYZ == 0"); T("O.DEFAULT is O.XYZ"); T("hash(O.YXZ)")
g = RndGrainGen(0.5, 1.0, 0.1, 0.2)
T("g.getMinGrainRadius()", dict(globals(), g=g)); T("g.getMaxGrainRadius()", dict(globals(), g=g)); T("g.getMinParticleRadius()", dict(globals(), g=g)); T("g.getMaxParticleRadius()", dict(globals(), g=g))
T("g.getGrain(SimpleSphere(Vec3(0,0,0), 1.0))", dict(globals(), g=g))
T("g.getGrain()", dict(globals(), g=g))
p = T("ParticleRndPackPrms(10.0, 0.1, 0.5)"); print([x for x in dir(p) if not x.startswith('__')])
q = T("GrainRndPackPrms(10.0, g)", dict(globals(), g=g)); print([x for x in dir(q) if not x.startswith('__')])
T("GrainRndPackPrms(10.0, g, 4)", dict(globals(), g=g))
print("--- SphericalGrainGen module members defined there:")
import inspect
for modname in ['SphericalGrainGen','SingleParticleGrainGen']:
    mod = getattr(G, modname)
    for name, obj in vars(mod).items():
        if inspect.isclass(obj) and obj.__module__ == mod.__name__:
            print(modname, "class", name, "bases", [b.__name__ for b in obj.__bases__])
            for mn, mo in vars(obj).items():
                if callable(mo): 
                    try: sig = str(inspect.signature(mo))
                    except Exception as e: sig = "?"
                    print("    ", mn, sig, "|", (mo.__doc__ or '').strip().split('\n')[0][:120])
        elif inspect.isfunction(obj) and obj.__module__ == mod.__name__:
            print(modname, "func", name, inspect.signature(obj))
