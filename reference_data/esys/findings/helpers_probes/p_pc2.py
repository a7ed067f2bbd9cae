from common import *
import math
T("SimpleSphere(Vec3(0,0,0), 0.5).getMass()")
T("SimpleSphere(Vec3(0,0,0), 0.5, 1, 2, 3.0).getMass()")
def rot(axis, pt, pos):
    pc = ParticleCollection(); pc.createParticle(SimpleSphere(Vec3(*pos), 0.1, 0))
    pc.rotate(Vec3(*axis), Vec3(*pt))
    return tuple(round(v, 12) for v in list(pc)[0].getPos())
h = math.pi/2
print("z +90 (1,0,0):", rot((0,0,h),(0,0,0),(1,0,0)))
print("z +90 (0,1,0):", rot((0,0,h),(0,0,0),(0,1,0)))
print("x +90 (0,1,0):", rot((h,0,0),(0,0,0),(0,1,0)))
print("y +90 (0,0,1):", rot((0,h,0),(0,0,0),(0,0,1)))
print("z +90 about (1,1,0) of (2,1,0):", rot((0,0,h),(1,1,0),(2,1,0)))
print("z +45 (1,0,0):", rot((0,0,math.pi/4),(0,0,0),(1,0,0)))
print("zero axis:", rot((0,0,0),(0,0,0),(1,2,3)))
# SimpleSphere.rotate alone
s = SimpleSphere(Vec3(1,0,0), 0.1)
T("s.rotate.__doc__", dict(globals(), s=s))
X("s.rotate(Vec3(0,0,%r), Vec3(0,0,0))" % h, dict(globals(), s=s)); print(str(s.getPos()))
# SimpleSphereCollection rotate
ssc = SimpleSphereCollection(); ssc.create(SimpleSphere(Vec3(1,0,0), 0.1))
ssc.rotate(Vec3(0,0,h), Vec3(0,0,0)); print("ssc:", str(list(ssc)[0].getPos()))
