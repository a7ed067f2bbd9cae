from common import *
import random, math
X("v = ParticleIdPairVector([ParticleIdPair(1,2), ParticleIdPair(3,4)]); del v[0]")
S = lambda x,i,r=1.0,y=0,z=0: SimpleSphere(Vec3(x,y,z),r,i)
tp = lambda it: [tuple(x) for x in it]
n = SimpleSphereNeighbours()
A = [S(0,10), S(2,4), S(4,7), S(0,1,y=2)]
print("default n, A:", tp(n.getNeighbours(A)))
B = [S(6,3), S(8, 2)]
print("add B (cross with 7 at x=4 touching 3 at 6):", tp(n.getNeighbours(B)), "numpairs", n.getNumIdPairs(), "numSph", n.getNumSpheres(), "iter n:", tp(n))
print("A again:", tp(n.getNeighbours(A)), n.getNumIdPairs(), n.getNumSpheres(), tp(n))
# threshold
def thr(gap, md=None):
    nn = SimpleSphereNeighbours() if md is None else SimpleSphereNeighbours(md)
    L = [S(0,0), S(2+gap,1)]
    return tp(nn.getNeighbours(L))
for g in [0, 0.005, 0.01, 0.0100001, 0.02]:
    print("default md gap", g, thr(g))
for g in [0, 0.1, 0.1000001, -0.5]:
    print("md=0.1 gap", g, thr(g, 0.1))
print("md=0 gap 0", thr(0, 0.0), "gap -1e-9", thr(-1e-9, 0.0))
# threshold bisection compare with ConnectionFinder rule
def found(x, r1, r2, md):
    nn = SimpleSphereNeighbours(md, BoundingBox(Vec3(-10,-10,-10),Vec3(10,10,10)))
    L = [SimpleSphere(Vec3(0,0,0),r1,0), SimpleSphere(Vec3(x,0,0),r2,1)]
    return len(nn.getNeighbours(L))==1
random.seed(4)
ok=0; ok2=0; N=0
for _ in range(40):
    r1=random.uniform(0.1,1.5); r2=random.uniform(0.1,1.5); md=random.choice([0.0,0.1,random.uniform(0,0.3)])
    lo,hi=0.0,10.0
    for _ in range(200):
        mid=(lo+hi)/2
        if mid in (lo,hi): break
        if found(mid,r1,r2,md): lo=mid
        else: hi=mid
    tn=math.nextafter(lo,10); N+=1
    f=lambda d: d*d <= ((md+r1)+r2)**2
    g=lambda d: d - (r1+r2) <= md
    if f(lo) and not f(tn): ok+=1
    if g(lo) and not g(tn): ok2+=1
print("SSN threshold: d^2<=((md+r1)+r2)^2 matches", ok, "/", N, "; d-(r1+r2)<=md matches", ok2)
# order on a random set
random.seed(3)
ids = random.sample(range(100), 40)
sph = [SimpleSphere(Vec3(random.uniform(0,4),random.uniform(0,4),random.uniform(0,4)), random.uniform(0.3,0.6), i) for i in ids]
nn = SimpleSphereNeighbours(0.05, BoundingBox(Vec3(0,0,0),Vec3(4,4,4)))
L = tp(nn.getNeighbours(sph))
print("random: n", len(L), "sorted?", L==sorted(L), "first 12", L[:12])
cf = ConnectionFinder(0.05, 0, sph)
print("same set as ConnectionFinder?", set(L)==set((c.getId1(),c.getId2()) for c in cf))
print("iter(nn) order == returned?", tp(nn)==L, "iter sorted?", tp(nn)==sorted(tp(nn)))
