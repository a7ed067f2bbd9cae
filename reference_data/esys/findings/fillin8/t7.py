"""symmetries on the Y line and X line: D sign, mirror along, mirror across (random set)."""
import sys, random, collections; sys.path.insert(0,'../fillin')
from oracle import fillinwp2
random.seed(5)
def g(a,b): return round(random.uniform(a,b)*256)/256
st = collections.Counter()
def L(p1,p2,D,r1,r2): return fillinwp2(p1+[0.0],p2+[0.0],[0.0,0.0,0.0],D+[0.0],r1,r2)
for it in range(300):
    u1,u2 = g(-2,2), g(-2,2); r1,r2 = g(0.3,1.5), g(0.3,1.5); v1 = g(0.1,2.5); v2 = g(0.1,2.5)
    # X line
    o = L([u1,v1],[u2,v2],[1.0,0.0],r1,r2)
    if not o[0]: continue
    st['n'] += 1
    def same(a, b, sx, sy): return a[0] and a[2]==b[2] and a[1][0]==sx*b[1][0] and a[1][1]==sy*b[1][1]
    st['X D-'] += same(L([u1,v1],[u2,v2],[-1.0,0.0],r1,r2), o, 1, 1)
    st['X mirror along'] += same(L([-u1,v1],[-u2,v2],[1.0,0.0],r1,r2), o, -1, 1)
    st['X mirror along + D-'] += same(L([-u1,v1],[-u2,v2],[-1.0,0.0],r1,r2), o, -1, 1)
    st['X mirror across'] += same(L([u1,-v1],[u2,-v2],[1.0,0.0],r1,r2), o, 1, -1)
    y = L([v1,u1],[v2,u2],[0.0,1.0],r1,r2)
    st['Y D-'] += same(L([v1,u1],[v2,u2],[0.0,-1.0],r1,r2), y, 1, 1)
    st['Y mirror along'] += same(L([v1,-u1],[v2,-u2],[0.0,1.0],r1,r2), y, 1, -1)
    st['Y mirror along + D-'] += same(L([v1,-u1],[v2,-u2],[0.0,-1.0],r1,r2), y, 1, -1)
    st['Y mirror across'] += same(L([-v1,u1],[-v2,u2],[0.0,1.0],r1,r2), y, -1, 1)
    st['Y mirror across + D-'] += same(L([-v1,u1],[-v2,u2],[0.0,-1.0],r1,r2), y, -1, 1)
    st['X mirror across + D-'] += same(L([u1,-v1],[u2,-v2],[-1.0,0.0],r1,r2), o, 1, -1)
for k in sorted(st): print(k, st[k])
