import pickle, math, sys
sys.path.insert(0,'/work/main/reference_data/esys/findings/fillin')
from oracle import fillinwp2
cases=pickle.load(open('c1.pkl','rb'))
for k in (-30,-10,-3,1,3,10,30):
    s=2.0**k; same=0
    for p1,p2,r1,r2,o in cases:
        o2=fillinwp2([p1[0]*s,p1[1]*s,0],[p2[0]*s,p2[1]*s,0],[0,0,0],[1,0,0],r1*s,r2*s)
        same+= o2[0] and o2[2]==o[2]*s and o2[1][0]==o[1][0]*s
    print(k,same,len(cases))
