import sys, random, math
sys.path.insert(0,'/work/main/reference_data/esys/findings/fillin')
from oracle import fillin3
from c3diag import coord, n2
random.seed(21)
def q(x,b): return round(x*2**b)/2**b
for bits in (6,8,10,12,14):
    res=[0,0,0]; cnt=0
    while cnt<200:
        ps=[[q(random.uniform(-1,1),bits) for _ in range(3)] for _ in range(4)]
        r=random.uniform(0.05,0.3)
        o=fillin3(*ps,r,r,r,r)
        if not o[0]: continue
        cnt+=1
        p1=ps[0]
        E=[([pj[i]-p1[i] for i in range(3)],0.5*(n2(pj)-n2(p1))) for pj in ps[1:]]
        x=[coord(E,k,None) for k in range(3)]
        for k in range(3): res[k]+=x[k]==o[1][k]
    print(bits,res,cnt)
