from common import *
import math
def found(p1, r1, p2, r2, md, cls=ConnectionFinder):
    c = SimpleSphereCollection()
    c.create(SimpleSphere(Vec3(*p1), r1, 0)); c.create(SimpleSphere(Vec3(*p2), r2, 1))
    return len(list(cls(md, 0, c))) == 1
def thresh(r1,r2,md, cls=ConnectionFinder, x0=0.0):
    lo, hi = x0, x0+10.0
    for _ in range(200):
        mid = (lo+hi)/2
        if mid==lo or mid==hi: break
        if found((x0,0,0),r1,(mid,0,0),r2,md,cls): lo=mid
        else: hi=mid
    return lo
for (r1,r2,md) in [(1,1,0.1),(1,1,0),(0.5,0.3,0.1),(0.7,0.9,0.05),(1,1,1e-9),(0.25,0.25,0.0)]:
    for cls in (ConnectionFinder, DistConnections):
        t = thresh(r1,r2,md,cls)
        print(cls.__name__, r1,r2,md, "max connected dx=%r"%t, "r1+r2+md=%r"%(r1+r2+md), "excess=%g"%(t-(r1+r2+md)), "rel=%g"%((t-(r1+r2+md))/(r1+r2+md)))
