"""Y line: when does the global candidate match lib(D=+e_y) vs lib(D=-e_y)?  correlate with signs."""
import sys, random, collections; sys.path.insert(0,'../fillin')
from oracle import fillinwp2
from cand import wp2
random.seed(11)
def g(a,b): return round(random.uniform(a,b)*256)/256
st = collections.Counter()
def L(p1,p2,D,r1,r2): return fillinwp2(p1+[0.0],p2+[0.0],[0.0,0.0,0.0],D+[0.0],r1,r2)
for it in range(1500):
    u1,u2 = g(-2,2), g(-2,2); r1,r2 = g(0.3,1.5), g(0.3,1.5); v1 = g(0.1,2.5); v2 = g(0.1,2.5)
    p1,p2=[v1,u1],[v2,u2]
    a = L(p1,p2,[0.0,1.0],r1,r2); b = L(p1,p2,[0.0,-1.0],r1,r2)
    if not a[0]: continue
    c = wp2(p1,p2,[0.0,0.0],[0.0,1.0],r1,r2,0,2)
    if c is None or a[2]==b[2]: continue
    ma, mb = c[1]==a[2], c[1]==b[2]
    du = u2-u1; y = a[1][1]
    for nm, sg in (('du',du>0),('y',y>0),('u1',u1>0),('u2',u2>0),('u1+u2',u1+u2>0),('|u1|>|u2|',abs(u1)>abs(u2)), ('y-u2', y>u2), ('y-u1',y>u1)):
        st[(nm, sg, ma, mb)] += 1
for nm in ('du','y','u1','u2','u1+u2','|u1|>|u2|','y-u2','y-u1'):
    print(nm, [(sg, ma, mb, st[(nm,sg,ma,mb)]) for sg in (True,False) for ma in (True,False) for mb in (True,False) if st[(nm,sg,ma,mb)]])
