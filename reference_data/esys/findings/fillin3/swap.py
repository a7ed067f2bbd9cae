# symmetry probes of the 2D r (equal radii): swap p2,p3; also compare centre bits
import sys, pickle
sys.path.insert(0,'/work/main/reference_data/esys/findings/fillin')
from oracle import fillin2
eqT=pickle.load(open('eqT.pkl','rb')); cp=pickle.load(open('cp.pkl','rb'))
for name,S in (('T0',eqT[0.0]),('T256',eqT[256.0]),('cp256',cp[256.0])):
    same_r=same_c=0
    for P,r,o in S:
        Q=[p+[0.0] for p in P]
        o2=fillin2(Q[0],Q[2],Q[1],r,r,r)
        same_r+=o2[2]==o[2]; same_c+=o2[1][:2]==o[1][:2]
    print(name,'swap23 same r',same_r,'same centre',same_c,len(S))
