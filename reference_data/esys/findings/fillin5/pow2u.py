# probe: u-coefficients (x-differences) powers of two -> stage 1 products exact; test M.z only
import random
from common import *
from fam1 import S, rows, E
rnd=random.Random(5)
C=[]
while len(C)<300:
    p1=[rnd.uniform(-1,1) for _ in range(3)]
    ps=[p1]
    for cx in (rnd.choice([1,0.5,-0.5,-1,2,0.25]),rnd.choice([1,0.5,-0.5,-1,0.25]),rnd.choice([1,0.5,-1,-0.25,-2])):
        ps.append([p1[0]+cx,rnd.uniform(-1,1),rnd.uniform(-1,1)])
    if any(ps[j][0]-p1[0]==0 for j in (1,2,3)): continue
    r=rnd.uniform(0.05,0.3)
    o=fillin3(*ps,r,r,r,r)
    if o[0]: C.append((ps,[r]*4,o))
k=2;u=0;w=1
for nm,f in S.items():
  for o3 in (0,3):
    m=0
    for ps,rs,o in C:
        a2,a3,a4=rows(ps)
        c2,c3,c4=a2[u],a3[u],a4[u]
        sel=lambda row:[row[w],row[k],row[3]]
        E3=E(sel(a3),sel(a2),c3,c2,c4,o3); E4=E(sel(a4),sel(a2),c4,c2,c3,o3)
        try: v=f(E3,E4)
        except ZeroDivisionError: v=None
        m+=v==o[1][k]
    print(nm,o3,m,len(C))
