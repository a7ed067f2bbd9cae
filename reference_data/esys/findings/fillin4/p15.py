import pickle, math, sys
sys.path.insert(0,'/work/main/reference_data/esys/findings/fillin')
from oracle import fillinwp2
cases=pickle.load(open('c1.pkl','rb'))
for k in (-20,-22,-24,-26):
    s=2.0**k; diff=[];same=[]
    for p1,p2,r1,r2,o in cases:
        o2=fillinwp2([p1[0]*s,p1[1]*s,0],[p2[0]*s,p2[1]*s,0],[0,0,0],[1,0,0],r1*s,r2*s)
        kk=abs((p2[1]+r2)-(p1[1]+r1))*s
        (same if (o2[0] and o2[2]==o[2]*s) else diff).append(kk)
    print(k,'diff max/min kk',max(diff),min(diff),'same min kk',min(x for x in same if x>0) if same else None, len(diff))
