"""point reflection P -> -P with D fixed; and n-orientation effects."""
import sys, random, collections; sys.path.insert(0,'../fillin')
from oracle import fillinwp2
random.seed(5)
def g(a,b): return round(random.uniform(a,b)*256)/256
st = collections.Counter()
def L(p1,p2,D,r1,r2): return fillinwp2(p1+[0.0],p2+[0.0],[0.0,0.0,0.0],D+[0.0],r1,r2)
def same(a, b, sx, sy): return a[0] and a[2]==b[2] and a[1][0]==sx*b[1][0] and a[1][1]==sy*b[1][1]
for it in range(300):
    u1,u2 = g(-2,2), g(-2,2); r1,r2 = g(0.3,1.5), g(0.3,1.5); v1 = g(0.1,2.5); v2 = g(0.1,2.5)
    o = L([u1,v1],[u2,v2],[1.0,0.0],r1,r2)
    if not o[0]: continue
    st['n'] += 1
    st['X point refl'] += same(L([-u1,-v1],[-u2,-v2],[1.0,0.0],r1,r2), o, -1, -1)
    st['X point refl D-'] += same(L([-u1,-v1],[-u2,-v2],[-1.0,0.0],r1,r2), o, -1, -1)
    y = L([v1,u1],[v2,u2],[0.0,1.0],r1,r2)
    st['Y point refl'] += same(L([-v1,-u1],[-v2,-u2],[0.0,1.0],r1,r2), y, -1, -1)
    # Y line with discs on the negative-x side and D = e_y  vs positive side D = -e_y
    st['Y(-v,u),D=+y == Y(v,u),D=+y'] += same(L([-v1,u1],[-v2,u2],[0.0,1.0],r1,r2), y, -1, 1)
print(st)
