# equal radii, coarse points (p on a 2^-10 grid near T, so |p|^2, rhs, N, det are exact), saved to cp.pkl
import sys, random, pickle
sys.path.insert(0,'/work/main/reference_data/esys/findings/fillin')
from oracle import fillin2
random.seed(9); out={}
for T in (16.0,256.0):
    cs=[]
    while len(cs)<300:
        P=[[T+random.randint(-2**10,2**10)/2**10,T+random.randint(-2**10,2**10)/2**10] for _ in range(3)]
        r=random.randint(13,77)/2**8
        o=fillin2(P[0]+[0.0],P[1]+[0.0],P[2]+[0.0],r,r,r)
        if o[0]: cs.append((P,r,o))
    out[T]=cs
pickle.dump(out,open('cp.pkl','wb'))
