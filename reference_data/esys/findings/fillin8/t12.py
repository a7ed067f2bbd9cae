"""Y and X lines: D-sign sensitivity when u1 = 0 or u2 = 0 (one disc on the normal through Q), or Q shifted."""
import sys, random, collections; sys.path.insert(0,'../fillin')
from oracle import fillinwp2
random.seed(13)
def g(a,b): return round(random.uniform(a,b)*256)/256
st = collections.Counter()
def L(p1,p2,D,r1,r2): return fillinwp2(p1+[0.0],p2+[0.0],[0.0,0.0,0.0],D+[0.0],r1,r2)
for it in range(600):
    r1,r2 = g(0.3,1.5), g(0.3,1.5); v1 = g(0.1,2.5); v2 = g(0.1,2.5)
    for mode in ('u1=0','u2=0','both'):
        u1,u2 = g(-2,2), g(-2,2)
        if mode=='u1=0': u1 = 0.0
        if mode=='u2=0': u2 = 0.0
        for lab,p1,p2,D,Dm in (('X',[u1,v1],[u2,v2],[1.0,0.0],[-1.0,0.0]),('Y',[v1,u1],[v2,u2],[0.0,1.0],[0.0,-1.0])):
            a = L(p1,p2,D,r1,r2); b = L(p1,p2,Dm,r1,r2)
            if not a[0]: continue
            k = lab+' '+mode
            st[k+' n'] += 1; st[k+' r same'] += a[2]==b[2]
for k in sorted(st): print(k, st[k])
