import pickle, math, sys
sys.path.insert(0,'/work/main/reference_data/esys/findings/fillin')
from oracle import fillinwp2
cases=pickle.load(open('c1.pkl','rb'))
same=my=0; mirror=0
for p1,p2,r1,r2,o in cases:
    o2=fillinwp2(p1,p2,[0,0,0],[-1,0,0],r1,r2)
    same+=o2[2]==o[2]; my+=o2[1][1]==o2[2]
    # mirrored problem: discs below line, D=(1,0)
    o3=fillinwp2([p1[0],-p1[1],0],[p2[0],-p2[1],0],[0,0,0],[1,0,0],r1,r2)
    mirror+= o3[2]==o2[2] and o3[1][0]==o2[1][0]
print(same,my,mirror,len(cases))
