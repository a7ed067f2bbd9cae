from common import *
def conns(c):
    return [(x.getId1(), x.getId2(), x.getTag()) for x in c]
# two-sphere threshold tests
def two(d, r1=1.0, r2=1.0, maxDist=0.1, ids=(0,1), cls=ConnectionFinder):
    c = SimpleSphereCollection()
    c.create(SimpleSphere(Vec3(0,0,0), r1, ids[0]))
    c.create(SimpleSphere(Vec3(d,0,0), r2, ids[1]))
    cf = cls(maxDist, 5, c)
    return conns(cf)
for cls in (ConnectionFinder, DistConnections):
  print("=== class", cls.__name__)
  for d in [2.0, 2.05, 2.1, 2.1000000001, 2.0999999999, 2.15, 1.5, 0.0]:
    print("centre dist", d, "r=1,1 maxDist=0.1 ->", two(d, cls=cls))
  print("r1=1,r2=0.5 d=1.6 md=0.1", two(1.6, 1.0, 0.5, cls=cls))
  print("r1=1,r2=0.5 d=1.61 md=0.1", two(1.61, 1.0, 0.5, cls=cls))
  print("ids 7,3", two(2.0, ids=(7,3), cls=cls))
  print("maxDist=0 d=2.0", two(2.0, maxDist=0.0, cls=cls))
  print("maxDist=0 d=1.99", two(1.99, maxDist=0.0, cls=cls))
  print("maxDist=-0.1 d=2.0", two(2.0, maxDist=-0.1, cls=cls))
  print("maxDist=-0.1 d=1.9", two(1.9, maxDist=-0.1, cls=cls))
