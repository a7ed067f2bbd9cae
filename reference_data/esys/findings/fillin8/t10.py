"""D sign on Y and X lines: which outputs change."""
import sys, random, collections; sys.path.insert(0,'../fillin')
from oracle import fillinwp2
from cand import wp2
random.seed(5)
def g(a,b): return round(random.uniform(a,b)*256)/256
st = collections.Counter()
def L(p1,p2,D,r1,r2): return fillinwp2(p1+[0.0],p2+[0.0],[0.0,0.0,0.0],D+[0.0],r1,r2)
for it in range(300):
    u1,u2 = g(-2,2), g(-2,2); r1,r2 = g(0.3,1.5), g(0.3,1.5); v1 = g(0.1,2.5); v2 = g(0.1,2.5)
    for lab,p1,p2,D,Dm in (('X',[u1,v1],[u2,v2],[1.0,0.0],[-1.0,0.0]),('Y',[v1,u1],[v2,u2],[0.0,1.0],[0.0,-1.0])):
        a = L(p1,p2,D,r1,r2); b = L(p1,p2,Dm,r1,r2)
        if not a[0]: continue
        st[lab+' n'] += 1
        st[lab+' r same'] += a[2]==b[2]; st[lab+' x same'] += a[1][0]==b[1][0]; st[lab+' y same'] += a[1][1]==b[1][1]
        c = wp2(p1,p2,[0.0,0.0],D,r1,r2,0,2)
        if c is None: st[lab+" cand None"] += 1; continue
        st[lab+' cand r = lib(D+)'] += c[1]==a[2]; st[lab+' cand r = lib(D-)'] += c[1]==b[2]
        st[lab+' cand r = either'] += c[1] in (a[2], b[2])
for k in sorted(st): print(k, st[k])
