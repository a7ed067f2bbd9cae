# coarse points, two equal GENERIC radii and one different -> upe.pkl (keys: index of the odd one)
import sys, random, pickle
sys.path.insert(0,'/work/main/reference_data/esys/findings/fillin')
from oracle import fillin2
random.seed(43); out={}
for which in (0,1,2):
    cs=[]
    while len(cs)<200:
        P=[[random.randint(-2**10,2**10)/2**10,random.randint(-2**10,2**10)/2**10] for _ in range(3)]
        r=random.uniform(0.05,0.3); rs=[r,r,r]; rs[which]=random.uniform(0.05,0.3)
        o=fillin2(P[0]+[0.0],P[1]+[0.0],P[2]+[0.0],*rs)
        if o[0]: cs.append((P,rs,o))
    out[which]=cs
pickle.dump(out,open('upe.pkl','wb'))
