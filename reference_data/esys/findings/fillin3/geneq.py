# equal-radius 2D cases, shifted by T (amplifies the quadratic's rounding), saved to eqT.pkl
import sys, random, pickle
sys.path.insert(0,'/work/main/reference_data/esys/findings/fillin')
from oracle import fillin2
out={}
for T in (0.0,16.0,256.0):
    random.seed(21); cs=[]
    while len(cs)<300:
        P=[[random.uniform(-1,1)+T,random.uniform(-1,1)+T] for _ in range(3)]
        r=random.uniform(0.05,0.3)
        o=fillin2(P[0]+[0.0],P[1]+[0.0],P[2]+[0.0],r,r,r)
        if o[0]: cs.append((P,r,o))
    out[T]=cs
pickle.dump(out,open('eqT.pkl','wb'))
