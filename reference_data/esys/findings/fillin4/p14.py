import pickle, math, sys
sys.path.insert(0,'/work/main/reference_data/esys/findings/fillin')
from oracle import fillinwp2
cases=pickle.load(open('c1.pkl','rb'))
for k in range(-14,-31,-2):
    s=2.0**k; same=fail=0; rel=[]
    for p1,p2,r1,r2,o in cases:
        o2=fillinwp2([p1[0]*s,p1[1]*s,0],[p2[0]*s,p2[1]*s,0],[0,0,0],[1,0,0],r1*s,r2*s)
        if not o2[0]: fail+=1; continue
        same+= o2[2]==o[2]*s and o2[1][0]==o[1][0]*s
        rel.append(abs(o2[2]/s-o[2])/o[2])
    rel.sort()
    print(k,same,fail,rel[len(rel)//2] if rel else None, rel[-1] if rel else None)
