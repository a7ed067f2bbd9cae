import pickle, math
from fractions import Fraction as F
cases=pickle.load(open('c1.pkl','rb'))
for p1,p2,r1,r2,o in cases[:40]:
    x=F(o[1][0]); r=F(o[2])
    res=[]
    for u,v,rr in ((p1[0],p1[1],r1),(p2[0],p2[1],r2)):
        u,v,rr=F(u),F(v),F(rr)
        res.append(float(((x-u)**2+(r-v)**2-(r+rr)**2)/(2*(r+rr))))  # ~ distance error
    print(' '.join('%10.2e'%z for z in res), '%10.2e'%math.ulp(o[2]))
