import pickle, math, sys
sys.path.insert(0,'/work/main/reference_data/esys/findings/fillin')
from oracle import fillinwp2
cases=pickle.load(open('c1.pkl','rb'))
for T in (1.0,4.0,16.0,-8.0):
  for ax in (0,1):
    same=0;xs=0
    for p1,p2,r1,r2,o in cases:
        d=[T,0] if ax==0 else [0,T]
        o2=fillinwp2([p1[0]+d[0],p1[1]+d[1],0],[p2[0]+d[0],p2[1]+d[1],0],[d[0],d[1],0],[1,0,0],r1,r2)
        same+=o2[2]==o[2]; xs+=(o2[1][0]-d[0]==o[1][0])
    print(T,ax,same,xs)
# Q moved along line only
for qx in (0.5,1.0,-3.0):
    same=0
    for p1,p2,r1,r2,o in cases:
        o2=fillinwp2(p1,p2,[qx,0,0],[1,0,0],r1,r2); same+=o2[2]==o[2] and o2[1][0]==o[1][0]
    print('qx',qx,same)
