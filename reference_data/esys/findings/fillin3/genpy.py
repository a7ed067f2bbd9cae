# Pythagorean equal-radius cases at T=256 (centre exact on a grid), saved to pyth.pkl
import sys, random, pickle
sys.path.insert(0,'/work/main/reference_data/esys/findings/fillin')
from oracle import fillin2
V=[(a,b) for a in range(-65,66) for b in range(-65,66) if a*a+b*b==65*65]
random.seed(6); cs=[]
while len(cs)<400:
    T=random.choice((256.0,64.0,1024.0)); j=random.choice((6,7,8))
    A=[T+random.randint(-2**10,2**10)/2**10, T+random.randint(-2**10,2**10)/2**10]
    ds=random.sample(V,3)
    P=[[A[0]+d[0]/2**j,A[1]+d[1]/2**j] for d in ds]
    r1=random.randint(1,2**5)/2**8
    if 65/2**j-r1<=0: continue
    o=fillin2(P[0]+[0.0],P[1]+[0.0],P[2]+[0.0],r1,r1,r1)
    if o[0]: cs.append((P,r1,o))
pickle.dump(cs,open('pyth.pkl','wb'))
print(sum(o[2]!=65/2**j-r for P,r,o in cs))
