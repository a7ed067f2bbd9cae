import sys, random, math
sys.path.insert(0,'/work/main/reference_data/esys/findings/fillin')
from oracle import *
random.seed(3)
def dirs():
    ps=[]
    for _ in range(4):
        v=[random.gauss(0,1) for _ in range(3)]; n=math.sqrt(sum(x*x for x in v))
        s=random.uniform(0.4,0.8); ps.append([x/n*s for x in v])
    return ps
ps=dirs(); c=[0.05,0.03,0.02]
for i in range(4):
    for k in range(3): ps[i][k]-=ps[0][k]
rs0=[math.dist(c,p)-0.1 for p in ps]
def run(j,k,val,ps=ps,rs=rs0):
    q=[list(p) for p in ps]; q[j][k]=val
    return fillin3(*q,*rs)
