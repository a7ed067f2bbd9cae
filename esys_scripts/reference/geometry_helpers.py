# The helper classes of esys.lsm and esys.lsm.geometry, printed: id pairs and their sets and
# vectors, tagged connections, connection finders, sphere neighbours, particle collections and
# grains, solid and hollow boxes, bounding spheres, orientations. Runs unchanged in ESyS's Python
# (/usr/bin/python3 geometry_helpers.py, no MPI needed) and in esys-rs (esys-rs run ...); the
# output of ESyS's is reference_data/esys/geometry/helpers_output.txt.
from esys.lsm import *
from esys.lsm.util import *
from esys.lsm.geometry import *

def pairs(it):
    return [(p[0], p[1]) for p in it]

def conns(it):
    return [(c.getId1(), c.getId2(), c.getTag()) for c in it]

p = ParticleIdPair(3, 1)
print("pair", p[0], p[1], len(p), list(p), p == ParticleIdPair(1, 3), p[-1])
s = ParticleIdPairSet([ParticleIdPair(3, 1), ParticleIdPair(1, 2), ParticleIdPair(1, 3), ParticleIdPair(3, 1)])
t = ParticleIdPairSet([ParticleIdPair(1, 2), ParticleIdPair(0, 5)])
print("set", len(s), pairs(s), ParticleIdPair(3, 1) in s, ParticleIdPair(0, 5) in s)
print("set ops", pairs(s.union(t)), pairs(s.intersection(t)), pairs(s.difference(t)))
v = ParticleIdPairVector([ParticleIdPair(3, 1), ParticleIdPair(1, 2)])
v.append(ParticleIdPair(9, 4))
print("vector", len(v), pairs(v), v[0][0], v[-1][1], ParticleIdPair(4, 9) in v)
v.clear()
print("vector cleared", len(v))
c = TaggedIdConnection(5, 2, 7)
print("connection", c.getId1(), c.getId2(), c.getTag(), TaggedIdConnection(5, 2).getTag(), TaggedIdConnection(c).getId1())

block = HexagBlock([2, 2, 2], 0.5)
cf = ConnectionFinder(0.01, 3, block)
print("finder", len(cf), cf.getNumConnections(), cf.getNumParticles(), conns(cf))
cf.addParticles(block, 4)
print("finder again", len(cf), cf.getNumParticles(), conns(cf)[:3])
A = [SimpleSphere(Vec3(0, 0, 0), 1.0, 10), SimpleSphere(Vec3(2, 0, 0), 1.0, 4), SimpleSphere(Vec3(4, 0, 0), 1.0, 7), SimpleSphere(Vec3(0, 2, 0), 1.0, 1)]
dc = DistConnections(0.0, 9, A)
print("dist", conns(dc))
B = [SimpleSphere(Vec3(0, 0, 0), 1.0, 0), SimpleSphere(Vec3(2.1, 0, 0), 1.0, 1), SimpleSphere(Vec3(4.2000000001, 0, 0), 1.0, 2), SimpleSphere(Vec3(4.2, 0, 0), 1.0, 2)]
print("threshold", conns(ConnectionFinder(0.1, 0, B)))
n = SimpleSphereNeighbours()
print("neighbours", pairs(n.getNeighbours(A)))
C = [SimpleSphere(Vec3(6, 0, 0), 1.0, 3), SimpleSphere(Vec3(8, 0, 0), 1.0, 2)]
print("neighbours more", pairs(n.getNeighbours(C)), n.getNumIdPairs(), n.getNumSpheres(), pairs(n))
pn = SimpleSphereNeighbours(0.01, BoundingBox(Vec3(-10, -10, -10), Vec3(10, 10, 10)), [True, False, False])
P = [SimpleSphere(Vec3(-9.5, 0, 0), 0.5, 1), SimpleSphere(Vec3(9.5, 0, 0), 0.5, 2), SimpleSphere(Vec3(-9, 3, 0), 0.5, 3), SimpleSphere(Vec3(9, 3, 0), 0.5, 4)]
print("periodic", pairs(pn.getNeighbours(P)))

pc = ParticleCollection()
r = pc.createParticle(SimpleSphere(Vec3(1, 2, 3), 0.5, 7))
pc.createParticle(SimpleSphere(Vec3(-1, 0, 0), 0.25, 2))
bb = pc.getParticleBBox()
print("collection", pc.getNumParticles(), len(pc), bb.getMinPt(), bb.getMaxPt())
r.setRadius(0.75)
print("live", [q.getRadius() for q in pc], [q.getId() for q in pc])
pc.translate(Vec3(1, 0, 0))
print("translated", [tuple(q.getPosn()) for q in pc])
e = ParticleCollection().getParticleBBox()
print("empty bbox", e.getMinPt()[0] > 1e308, e.getMaxPt()[0] < -1e308)
g = Grain()
g2 = Grain(5)
g.createParticle(SimpleSphere(Vec3(0, 0, 0), 1.0, 1))
print("grain", g.getId(), g2.getId(), g.getNumParticles())
g2.setId(8)
gc = GrainCollection()
gg = gc.createGrain()
gc.createGrain(3).createParticle(SimpleSphere(Vec3(0, 0, 0), 1.0, 1))
gg.createParticle(SimpleSphere(Vec3(1, 0, 0), 1.0, 2))
gg.createParticle(SimpleSphere(Vec3(2, 0, 0), 1.0, 3))
print("grains", gc.getNumGrains(), len(gc), gc.getNumParticles(), [x.getId() for x in gc], [x.getNumParticles() for x in gc.getGrainIterator()])

sb = SolidBox(Vec3(0, 0, 0), Vec3(10, 10, 10))
hb = HollowBox(BoundingBox(Vec3(0, 0, 0), Vec3(10, 10, 10)))
print("solid", sb.intersects(Vec3(5, 5, 5), 0.0), sb.intersects(Vec3(-1, -1, -1), 1.7320508075688774), sb.intersects(Vec3(-1, -1, -1), 1.7320508075688772), sb.intersects(SimpleSphere(Vec3(11, 5, 5), 1.0)))
print("hollow", hb.intersects(Vec3(5, 5, 5), 5.0), hb.intersects(Vec3(5, 5, 5), 4.999), hb.intersects(Vec3(10, 5, 5), 0.0), hb.intersects(Vec3(5, 5, 5), 100.0))
print("box", hb.getMinPt(), hb.getMaxPt(), hb.getCentre(), hb.getSize(), hb.intersectsWith(Vec3(10, 10, 10)), hb.intersectsWith(Vec3(11, 10, 10)))
bs = BoundingSphere(Vec3(1, 2, 3), 4.5)
print("bounding sphere", bs.getCentre(), bs.getCenter(), bs.getRadius(), BoundingSphere().getRadius())
print("orientation", int(Orientation()), int(Orientation(4)), int(Orientation.ZYX))
