from common import *
import random
T("ConnectionFinder().addParticles()")
T("ConnectionFinder().addParticles(1,2,3)")
cf = ConnectionFinder(0.0, 1)
T("cf.addParticles([SimpleSphere(Vec3(0,0,0),1.0,0), SimpleSphere(Vec3(2,0,0),1.0,1)], 7)")
print([(c.getId1(), c.getId2(), c.getTag()) for c in cf])
T("cf.addParticles([SimpleSphere(Vec3(4,0,0),1.0,2)])")
print([(c.getId1(), c.getId2(), c.getTag()) for c in cf])
# default maxDist
def two(gap, cls, *a):
    c = cls(*a)
    c.addParticles([SimpleSphere(Vec3(0,0,0),1.0,0), SimpleSphere(Vec3(2+gap,0,0),1.0,1)])
    return len(c)
for cls in (ConnectionFinder, DistConnections):
  for gap in [0, 1e-6, 1e-5, 0.009,0.00999999, 0.01, 0.0100001, 0.05, 0.1]:
    print(cls.__name__, "default-ctor gap", gap, "->", two(gap, cls))
# same id twice
c = ConnectionFinder(0.0, 0, [SimpleSphere(Vec3(0,0,0),1.0,5), SimpleSphere(Vec3(2,0,0),1.0,5), SimpleSphere(Vec3(4,0,0),1.0,5)])
print("all id 5:", [(x.getId1(), x.getId2(), x.getTag()) for x in c], c.getNumParticles())
c = ConnectionFinder(0.0, 0, [SimpleSphere(Vec3(0,0,0),1.0,5), SimpleSphere(Vec3(2,0,0),1.0,6), SimpleSphere(Vec3(0,0,0),1.0,5), SimpleSphere(Vec3(2,0,0),1.0,6)])
print("dup 5,6:", [(x.getId1(), x.getId2(), x.getTag()) for x in c], c.getNumParticles())
# order test: random positions/ids
random.seed(3)
sph = []
ids = random.sample(range(100), 40)
for i in ids:
    sph.append(SimpleSphere(Vec3(random.uniform(0,4),random.uniform(0,4),random.uniform(0,4)), random.uniform(0.3,0.6), i))
for cls in (ConnectionFinder, DistConnections):
  c = cls(0.05, 0, sph)
  L = [(x.getId1(), x.getId2()) for x in c]
  print(cls.__name__, len(L), "sorted?", L==sorted(L), "id1<id2 always?", all(a<b for a,b in L))
  print("  first 15:", L[:15])
# check against brute force criterion
import math
br = set()
for a in range(len(sph)):
  for b in range(a+1,len(sph)):
    p,q = sph[a], sph[b]
    d2 = sum((p.getPos()[k]-q.getPos()[k])**2 for k in range(3))
    if d2 <= (0.05+p.getRad()+q.getRad())**2: br.add((min(p.getId(),q.getId()), max(p.getId(),q.getId())))
print("brute == CF set?", br == set(L))
