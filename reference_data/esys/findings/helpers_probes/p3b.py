from esys.lsm import *; from esys.lsm.util import *; from esys.lsm.geometry import *
for cls in ['TaggedIdConnection','ConnectionFinder','DistConnections','SimpleSphereNeighbours','ParticleCollection','BoundingSphere','HollowBox','SolidBox','TaggedIdConnectionIterator','SsNeighbourParticleIdPairIterator','BoundingBox','SimpleSphere','SimpleSphereCollection','Grain','GrainCollection','GrainCollectionGrainIterator','RndGrainGen','GrainRndPackPrms','ParticleRndPackPrms','GougeConfigPrms','GougeConfig','GrainRandomBoxPacker','SphericalGrainGen','SingleParticleGrainGen','Orientation','PathSearcher','Process','ThreadedWriter']:
    c = globals()[cls]
    print(cls, c.__module__, "own:", sorted(c.__dict__.keys()))
