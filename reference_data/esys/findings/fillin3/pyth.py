# circles centred on a grid point A, p_k = A + d_k with |d_k| = 65*2^-j exactly (Pythagorean);
# every candidate intermediate that is a polynomial in A and p is exact. Does the library's r
# come out exact (65*2^-j - r1)?
import sys, random
sys.path.insert(0,'/work/main/reference_data/esys/findings/fillin')
from oracle import fillin2
from fractions import Fraction as F
V=[(a,b) for a in range(-65,66) for b in range(-65,66) if a*a+b*b==65*65]
random.seed(5)
for T in (0.0,256.0):
  for j in (7,8):
    good=bad=0; ex=[]
    for _ in range(200):
        A=[T+random.randint(-2**10,2**10)/2**10, T+random.randint(-2**10,2**10)/2**10]
        ds=random.sample(V,3)
        P=[[A[0]+d[0]/2**j,A[1]+d[1]/2**j,0.0] for d in ds]
        r1=random.randint(1,2**5)/2**8
        R=65/2**j-r1
        if R<=0: continue
        o=fillin2(*P,r1,r1,r1)
        if not o[0]: continue
        det=(ds[1][0]-ds[0][0])*(ds[2][1]-ds[0][1])-(ds[1][1]-ds[0][1])*(ds[2][0]-ds[0][0])
        okc=(o[1][0]==A[0] and o[1][1]==A[1]); okr=o[2]==R
        if okr and okc: good+=1
        else: bad+=1; ex.append((okc,okr,float((F(o[2])-F(R))/F(2**-52*R)),det))
    print(T,j,good,bad,ex[:6])
