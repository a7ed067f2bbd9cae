"""Y line, kk = 0: y and x candidates (two-parabola forms etc.)"""
import sys, random, collections, math, itertools; sys.path.insert(0,'../fillin')
from oracle import fillinwp2
random.seed(7)
def g(a,b,k=256): return round(random.uniform(a,b)*k)/k
def L(p1,p2,D,r1,r2): return fillinwp2(p1+[0.0],p2+[0.0],[0.0,0.0,0.0],D+[0.0],r1,r2)
st=collections.Counter()
for it in range(400):
    u1,u2 = g(-2,2), g(-2,2); r1,r2 = g(0.3,1.5), g(0.3,1.5); v1 = g(0.1,2.5); v2 = v1 + r1 - r2
    if v2 <= 0 or u1==u2: continue
    P1=[v1,u1]; P2=[v2,u2]
    res = {s: L(P1,P2,[0.0,s],r1,r2) for s in (1.0,-1.0)}
    if not res[1.0][0]: continue
    st['n']+=1
    k1=v1+r1; k2=v2+r2
    cs = {}
    for cf in range(3):
        if cf==0: c1=(u1*u1+v1*v1)-r1*r1; c2=(u2*u2+v2*v2)-r2*r2
        if cf==1: c1=u1*u1+(v1*v1-r1*r1); c2=u2*u2+(v2*v2-r2*r2)
        if cf==2: c1=u1*u1+(v1-r1)*(v1+r1); c2=u2*u2+(v2-r2)*(v2+r2)
        cs['pp%d'%cf] = (k2*c1 - k1*c2)/(2*(k2*u1 - k1*u2))
        cs['pq%d'%cf] = (k2*c1 - k1*c2)/(2*k2*u1 - 2*k1*u2)
        cs['pr%d'%cf] = (c1 - c2)/(2*(u1 - u2))
        cs['ps%d'%cf] = (c2 - c1)/(2*(u2 - u1))
        cs['pt%d'%cf] = 0.5*(c2 - c1)/(u2 - u1)
    for k,v in cs.items():
        for s in (1.0,-1.0):
            st[k+' y%+d'%s] += v == res[s][1][1]
for k in sorted(st): print(k, st[k])
