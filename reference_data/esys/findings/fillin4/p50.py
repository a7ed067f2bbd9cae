import pickle, math, sys
sys.path.insert(0,'/work/main/reference_data/esys/findings/fillin')
from oracle import fillinwp2
cases=pickle.load(open('c1.pkl','rb'))
for Q,Dv in (([1,0,0],[-1,0,0]),([-1,0,0],[-1,0,0]),([1,0,0],[1,0,0]),([-1,0,0],[1,0,0]),([0.5,0,0],[-1,0,0]),([2,0,0],[-1,0,0]),([1,0,0],[-2,0,0])):
    s=sx=0
    for p1,p2,r1,r2,o in cases:
        a=fillinwp2(p1,p2,Q,Dv,r1,r2)
        s+=a[2]==o[2]; sx+=a[1][0]==o[1][0]
    print(Q,Dv,s,sx)
