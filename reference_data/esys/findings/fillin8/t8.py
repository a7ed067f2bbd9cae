"""X line, du = 0 (u1 = u2 = u): is the result covariant under u -> -u?  And how x depends on u."""
import sys, random, collections, math; sys.path.insert(0,'../fillin')
from oracle import fillinwp2
random.seed(7)
def g(a,b): return round(random.uniform(a,b)*256)/256
def L(p1,p2,D,r1,r2): return fillinwp2(p1+[0.0],p2+[0.0],[0.0,0.0,0.0],D+[0.0],r1,r2)
st = collections.Counter()
for it in range(200):
    u = g(-2,2); r1,r2 = g(0.3,1.5), g(0.3,1.5); v1 = g(0.1,2.5); v2 = g(0.1,2.5)
    o = L([u,v1],[u,v2],[1.0,0.0],r1,r2); m = L([-u,v1],[-u,v2],[1.0,0.0],r1,r2)
    if not o[0]: continue
    st['n'] += 1
    st['r same'] += o[2] == m[2]; st['x mirrored'] += o[1][0] == -m[1][0]
    # relation to u=0 case
    z = L([0.0,v1],[0.0,v2],[1.0,0.0],r1,r2)
    st['r same as u=0'] += o[2] == z[2]
    st['x = u + x0'] += o[1][0] == u + z[1][0]
    st['x = u - x0'] += o[1][0] == u - z[1][0]
    if it < 8: print(u, o, m, z)
print(st)
