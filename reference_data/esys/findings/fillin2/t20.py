import sys, random, math
sys.path.insert(0,'/work/main/reference_data/esys/findings/fillin')
from oracle import fillin3
from c3diag import coord, n2
random.seed(20)
def q(x,b=20): return round(x*2**b)/2**b
res={'z':[0,0],'x':[0,0],'y':[0,0]}
cnt=0
while cnt<300:
    p1=[q(random.uniform(-1,1)) for _ in range(3)]
    ps=[p1]
    for j in range(3):
        p=[random.uniform(-1,1) for _ in range(3)]
        p[0]=p1[0]+random.choice([-1,1])*2.0**-random.randint(0,2)
        ps.append(p)
    r=random.uniform(0.05,0.3)
    o=fillin3(*ps,r,r,r,r)
    if not o[0]: continue
    cnt+=1
    E=[([pj[i]-p1[i] for i in range(3)],0.5*(n2(pj)-n2(p1))) for pj in ps[1:]]
    x=[coord(E,k,None) for k in range(3)]
    for k,nm in ((0,'x'),(1,'y'),(2,'z')):
        res[nm][0]+=x[k]==o[1][k]; res[nm][1]+=1
print(res)
