import pickle, math, sys
sys.path.insert(0,'/work/main/reference_data/esys/findings/fillin')
from oracle import fillinwp2
cases=pickle.load(open('c1.pkl','rb'))
s=sx=sw=0
for p1,p2,r1,r2,o in cases:
    b=fillinwp2([-p1[0],p1[1],0],[-p2[0],p2[1],0],[0,0,0],[1,0,0],r1,r2)
    s+=b[2]==o[2]; sx+=b[1][0]==-o[1][0]
    w=fillinwp2(p2,p1,[0,0,0],[1,0,0],r2,r1)
    sw+=w[2]==o[2]
print(s,sx,sw)
