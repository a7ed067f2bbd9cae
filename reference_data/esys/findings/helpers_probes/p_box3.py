from common import *
import math
h = HollowBox(Vec3(0,0,0), Vec3(10,10,10)); s = SolidBox(Vec3(0,0,0), Vec3(10,10,10))
def thr(box, c):
    lo, hi = 0.0, 50.0
    if box.intersects(Vec3(*c), 0.0): return "true at r=0"
    for _ in range(200):
        m = (lo+hi)/2
        if m in (lo,hi): break
        if box.intersects(Vec3(*c), m): hi = m
        else: lo = m
    return hi
for c in [(-1,5,5), (-1,-1,5), (-1,-1,-1), (-3,-4,5), (-1,-2,-2), (13,14,15), (5,5,5), (1,5,5), (1,2,5), (1,2,3), (0.5,0.5,0.5)]:
    print(c, "Hollow min r:", repr(thr(h,c)), "Solid min r:", repr(thr(s,c)))
print("sqrt2", math.sqrt(2), "sqrt3", math.sqrt(3), "5", "sqrt(9)=3", "sqrt(3*9)", math.sqrt(27))
