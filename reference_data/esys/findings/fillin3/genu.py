# unequal radii, coarse grid (p on 2^-10 near T, radii k/2^8): every rhs order is exact. -> ucp.pkl
# also generic unequal cases with one radius different -> u1.pkl
import sys, random, pickle
sys.path.insert(0,'/work/main/reference_data/esys/findings/fillin')
from oracle import fillin2
random.seed(31); out={}
for T in (0.0,16.0):
    cs=[]
    while len(cs)<300:
        P=[[T+random.randint(-2**10,2**10)/2**10,T+random.randint(-2**10,2**10)/2**10] for _ in range(3)]
        rs=[random.randint(13,77)/2**8 for _ in range(3)]
        o=fillin2(P[0]+[0.0],P[1]+[0.0],P[2]+[0.0],*rs)
        if o[0]: cs.append((P,rs,o))
    out[T]=cs
pickle.dump(out,open('ucp.pkl','wb'))
out={}
for which in range(3):
    cs=[]
    while len(cs)<200:
        P=[[random.uniform(-1,1),random.uniform(-1,1)] for _ in range(3)]
        r=random.uniform(0.05,0.3); rs=[r,r,r]; rs[which]=random.uniform(0.05,0.3)
        o=fillin2(P[0]+[0.0],P[1]+[0.0],P[2]+[0.0],*rs)
        if o[0]: cs.append((P,rs,o))
    out[which]=cs
pickle.dump(out,open('u1.pkl','wb'))
