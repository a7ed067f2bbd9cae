"""signed-zero / tiny components of D: do they change bits? (trig or sign-of-zero detector)"""
import sys, random, collections; sys.path.insert(0,'../fillin')
from oracle import fillinwp2
random.seed(3)
def g(a,b,k=256): return round(random.uniform(a,b)*k)/k
st=collections.Counter()
Ds = {'X+':[(1.0,0.0),(1.0,-0.0),(1.0,1e-300),(1.0,-1e-300),(1.0,1e-17),(1.0,-1e-17),(1.0,1e-15)],
      'X-':[(-1.0,0.0),(-1.0,-0.0),(-1.0,1e-300),(-1.0,-1e-300),(-1.0,1e-17),(-1.0,-1e-17),(-1.0,1e-15)],
      'Y+':[(0.0,1.0),(-0.0,1.0),(1e-300,1.0),(-1e-300,1.0),(1e-17,1.0),(-1e-17,1.0),(1e-15,1.0)],
      'Y-':[(0.0,-1.0),(-0.0,-1.0),(1e-300,-1.0),(-1e-300,-1.0),(1e-17,-1.0),(-1e-17,-1.0),(1e-15,-1.0)]}
for it in range(200):
    u1,u2 = g(-2,2), g(-2,2); r1,r2 = g(0.3,1.5), g(0.3,1.5); v1 = g(0.1,2.5); v2 = g(0.1,2.5)
    for lab, L in Ds.items():
        if lab[0]=='X': p1=[u1,v1,0.0]; p2=[u2,v2,0.0]
        else: p1=[v1,u1,0.0]; p2=[v2,u2,0.0]
        base = fillinwp2(p1,p2,[0,0,0],[L[0][0],L[0][1],0.0],r1,r2)
        if not base[0]: continue
        st[lab+' n']+=1
        for i,D in enumerate(L[1:]):
            o = fillinwp2(p1,p2,[0,0,0],[D[0],D[1],0.0],r1,r2)
            st[lab+' same as base: %r'%(D,)] += (o[1][:2]==base[1][:2] and o[2]==base[2])
for k in sorted(st): print(k, st[k])
