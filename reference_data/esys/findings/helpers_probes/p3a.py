from esys.lsm import *; from esys.lsm.util import *; from esys.lsm.geometry import *
import traceback
def T(expr, g=globals()):
    try:
        r = eval(expr, g)
        print(">>>", expr, "=>", repr(r), "| type:", type(r).__name__)
        return r
    except Exception as e:
        print(">>>", expr, "!! %s: %s" % (type(e).__name__, e))
for cls in ['TaggedIdConnection','ConnectionFinder','DistConnections','SimpleSphereNeighbours','ParticleCollection','BoundingSphere','HollowBox','SolidBox','TaggedIdConnectionIterator','SsNeighbourParticleIdPairIterator']:
    c = globals()[cls]
    print("=====", cls, [x for x in dir(c) if not x.startswith('__')])
    print("MRO", [b.__name__ for b in c.__mro__])
    T(cls+"()")
    T(cls+"(1,2,3,4,5,6,7)")
