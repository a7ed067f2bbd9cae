from common import *
h = HollowBox(Vec3(0,0,0), Vec3(10,10,10)); s = SolidBox(Vec3(0,0,0), Vec3(10,10,10))
for c, r in [((5,5,5),100.0), ((5,5,5),8.66), ((5,5,5),8.661), ((5,5,5), 8.6602540378), ((5,5,5),0.0), ((10,5,5),0.0), ((0,0,0),0.0), ((-1,-1,-1), 1.7320508075688772), ((-1,-1,-1), 1.73205), ((20,5,5),10.0),((20,5,5),9.999999)]:
    print("centre", c, "r", r, "Hollow:", h.intersects(Vec3(*c), r), "Solid:", s.intersects(Vec3(*c), r), "Hollow(sphere):", h.intersects(SimpleSphere(Vec3(*c), r)))
# inverted box
hi = HollowBox(Vec3(10,10,10), Vec3(0,0,0)); si = SolidBox(Vec3(10,10,10), Vec3(0,0,0))
print("inverted hollow (5,5,5) r1:", hi.intersects(Vec3(5,5,5),1.0), "solid:", si.intersects(Vec3(5,5,5),1.0))
print("inverted hollow (5,5,9.5) r1:", hi.intersects(Vec3(5,5,9.5),1.0), "solid:", si.intersects(Vec3(5,5,9.5),1.0))
T("h.intersects(centre=Vec3(1,1,1), radius=1.0)", dict(globals()))
T("h.intersects(Vec3(1,1,1), 1)", dict(globals()))
T("h.intersects([1,1,1], 1.0)", dict(globals()))
T("h.getSize()")
