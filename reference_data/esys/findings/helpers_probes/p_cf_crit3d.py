from common import *
import random, math
random.seed(1)
def found(p1, r1, p2, r2, md, cls):
    c = SimpleSphereCollection()
    c.create(SimpleSphere(Vec3(*p1), r1, 0)); c.create(SimpleSphere(Vec3(*p2), r2, 1))
    return len(list(cls(md, 0, c))) == 1
def d2a(p1,p2): return ((p2[0]-p1[0])**2 + (p2[1]-p1[1])**2) + (p2[2]-p1[2])**2
def d2b(p1,p2): return ((p1[0]-p2[0])**2 + (p1[1]-p2[1])**2) + (p1[2]-p2[2])**2
forms = {
 'sqrt(d2)<=(md+r1)+r2': lambda p1,p2,r1,r2,md: math.sqrt(d2a(p1,p2)) <= (md+r1)+r2,
 'd2<=((md+r1)+r2)^2': lambda p1,p2,r1,r2,md: d2a(p1,p2) <= ((md+r1)+r2)**2,
 'sqrt(d2)-(r1+r2)<=md': lambda p1,p2,r1,r2,md: math.sqrt(d2a(p1,p2)) -(r1+r2) <= md,
 'sqrt(d2)<=(r1+r2)+md': lambda p1,p2,r1,r2,md: math.sqrt(d2a(p1,p2)) <= (r1+r2)+md,
 'hypot<=(md+r1)+r2': lambda p1,p2,r1,r2,md: math.dist(p1,p2) <= (md+r1)+r2,
}
for cls in (ConnectionFinder, DistConnections):
  agree = {k:0 for k in forms}; n=0; bad=[]
  for i in range(3000):
    r1 = random.uniform(0.2,1.5); r2 = random.uniform(0.2,1.5); md = random.choice([0.0, 0.1, random.uniform(0,0.5)])
    target = r1+r2+md
    dirv = [random.gauss(0,1) for _ in range(3)]; L = math.sqrt(sum(x*x for x in dirv)); dirv=[x/L for x in dirv]
    dd = target * (1 + random.choice([-1,0,1])*random.choice([0,1e-16,2e-16,4e-16,1e-15]))
    p1 = [random.uniform(-2,2) for _ in range(3)]
    p2 = [p1[k] + dd*dirv[k] for k in range(3)]
    res = found(p1,r1,p2,r2,md,cls)
    n+=1
    for k,f in forms.items():
        if f(p1,p2,r1,r2,md)==res: agree[k]+=1
        elif k=='sqrt(d2)<=(md+r1)+r2' and len(bad)<3: bad.append((p1,p2,r1,r2,md,res))
  print(cls.__name__, n, agree)
  for b in bad: print("  mismatch", b)
