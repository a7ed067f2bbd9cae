import sys, random
sys.path.insert(0,'/work/main/reference_data/esys/findings/fillin')
from oracle import fillin3
from t22 import rows, S
random.seed(28)
def q(x,b): return round(x*2**b)/2**b
for zero in (True,False):
  for bits in (8,10):
    m=[0,0,0]; cnt=0
    while cnt<200:
        ps=[[q(random.uniform(-1,1),bits) for _ in range(3)] for _ in range(4)]
        if zero:
            p1=ps[0]; ps=[[p[i]-p1[i] for i in range(3)] for p in ps]
        r=random.uniform(0.05,0.3)
        o=fillin3(*ps,r,r,r,r)
        if not o[0]: continue
        cnt+=1
        for k in range(3):
            E3,E4=rows(ps,k); m[k]+=S['cross'](E3,E4)==o[1][k]
    print('p1=0' if zero else 'p1!=0',bits,m)
