import sys, random, math
from fractions import Fraction as F
sys.path.insert(0,'/work/main/reference_data/esys/findings/fillin')
from oracle import fillinwp2
random.seed(7)
g=2.0**-8; n=0; okc=0; ex=0
for _ in range(300):
    u=random.randint(-200,200)*g
    p1=[u, random.randint(30,200)*g,0.0]; p2=[u, random.randint(30,200)*g,0.0]
    r1=random.randint(5,100)*g; r2=random.randint(5,100)*g
    if r1>=p1[1] or r2>=p2[1]: continue
    if abs(p1[1]-p2[1])<r1+r2: continue
    n+=1
    o=fillinwp2(p1,p2,[0.0,0.0,0.0],[1.0,0.0,0.0],r1,r2)
    okc+=o[0]
    if n<6: print(p1,p2,r1,r2,o)
print(n,okc)
