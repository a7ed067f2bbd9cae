from esys.lsm import *; from esys.lsm.util import *; from esys.lsm.geometry import *
import esys.lsm.geometry as g
print(g.SphericalGrainGen, [x for x in dir(g.SphericalGrainGen) if not x.startswith('__')])
print(g.SingleParticleGrainGen, [x for x in dir(g.SingleParticleGrainGen) if not x.startswith('__')])
for cls in ['Orientation','PathSearcher','Process','ThreadedWriter','GrainRndBoxPacker','RandomBoxPacker','HexagBlock','CubicBlock','SimpleBlock']:
    c = getattr(g,cls)
    print(cls, c, getattr(c,'__module__',None), "own:", sorted(c.__dict__.keys()) if hasattr(c,'__dict__') else None)
