from common import *
import random, math
random.seed(1)
def found(p1, r1, p2, r2, md, cls):
    c = SimpleSphereCollection()
    c.create(SimpleSphere(Vec3(*p1), r1, 0)); c.create(SimpleSphere(Vec3(*p2), r2, 1))
    return len(list(cls(md, 0, c))) == 1
forms = {
 'd-(r1+r2)<=md': lambda d2,d,r1,r2,md: d-(r1+r2) <= md,
 'd-r1-r2<=md': lambda d2,d,r1,r2,md: d-r1-r2 <= md,
 'd<=r1+r2+md': lambda d2,d,r1,r2,md: d <= r1+r2+md,
 'd2<=(r1+r2+md)^2': lambda d2,d,r1,r2,md: d2 <= (r1+r2+md)**2,
 'd<md+r1+r2': lambda d2,d,r1,r2,md: d <= (md+r1)+r2,
 'd-(r1+r2)<md': lambda d2,d,r1,r2,md: d-(r1+r2) < md,
}
for cls in (ConnectionFinder, DistConnections):
  agree = {k:0 for k in forms}; n=0
  for i in range(3000):
    r1 = random.uniform(0.2,1.5); r2 = random.uniform(0.2,1.5); md = random.choice([0.0, 0.1, random.uniform(0,0.5)])
    target = r1+r2+md
    dirv = [random.gauss(0,1) for _ in range(3)]; L = math.sqrt(sum(x*x for x in dirv)); dirv=[x/L for x in dirv]
    dd = target * (1 + random.choice([-1,0,1])*random.choice([0,1e-16,2e-16,4e-16,1e-15]))
    p1 = [random.uniform(-2,2) for _ in range(3)]
    p2 = [p1[k] + dd*dirv[k] for k in range(3)]
    res = found(p1,r1,p2,r2,md,cls)
    d2 = sum((p2[k]-p1[k])**2 for k in range(3)); d = math.sqrt(d2)
    n+=1
    for k,f in forms.items():
        if f(d2,d,r1,r2,md)==res: agree[k]+=1
  print(cls.__name__, n, agree)
