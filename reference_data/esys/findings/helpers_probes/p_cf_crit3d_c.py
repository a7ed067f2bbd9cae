from common import *
import random, math
random.seed(5)
def found(p1, r1, p2, r2, md, cls, ids=(0,1)):
    c = SimpleSphereCollection()
    c.create(SimpleSphere(Vec3(*p1), r1, ids[0])); c.create(SimpleSphere(Vec3(*p2), r2, ids[1]))
    return len(list(cls(md, 0, c))) == 1
def d2a(p1,p2): return ((p2[0]-p1[0])**2 + (p2[1]-p1[1])**2) + (p2[2]-p1[2])**2
f = lambda p1,p2,r1,r2,md: d2a(p1,p2) <= ((md+r1)+r2)**2
for cls in (ConnectionFinder, DistConnections):
  for i in range(3000):
    r1 = random.uniform(0.2,1.5); r2 = random.uniform(0.2,1.5); md = random.choice([0.0, 0.1, random.uniform(0,0.5)])
    target = r1+r2+md
    dirv = [random.gauss(0,1) for _ in range(3)]; L = math.sqrt(sum(x*x for x in dirv)); dirv=[x/L for x in dirv]
    dd = target * (1 + random.choice([-1,0,1])*random.choice([0,1e-16,2e-16,4e-16,1e-15]))
    p1 = [random.uniform(-2,2) for _ in range(3)]
    p2 = [p1[k] + dd*dirv[k] for k in range(3)]
    res = found(p1,r1,p2,r2,md,cls)
    if f(p1,p2,r1,r2,md)!=res:
        print(cls.__name__, "res",res, "p1",p1,"p2",p2,"r",r1,r2,"md",md)
        print("   d2=%r  R2=%r  R=%r  sqrt(d2)=%r" % (d2a(p1,p2), ((md+r1)+r2)**2, (md+r1)+r2, math.sqrt(d2a(p1,p2))))
        dx=[p2[k]-p1[k] for k in range(3)]
        print("   alt sums:", dx[0]**2+(dx[1]**2+dx[2]**2), (dx[0]**2+dx[2]**2)+dx[1]**2, math.fsum(x*x for x in dx))
        print("   R*R+?:", ((md+r1)+r2)*((md+r1)+r2), (r1+(md+r2))**2, (md+(r1+r2))**2)
