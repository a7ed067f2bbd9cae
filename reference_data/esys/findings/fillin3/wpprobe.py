# Sphere2D::FillInWP: does Q's position along the line matter? does D's sign? its length?
import sys, random
sys.path.insert(0,'/work/main/reference_data/esys/findings/fillin')
from oracle import fillinwp2
random.seed(2)
cnt={'Qx':0,'negD':0,'3D':0,'n':0}
for _ in range(200):
    p1=[random.uniform(-1,1),random.uniform(0.3,1),0.0]; p2=[random.uniform(-1,1),random.uniform(0.3,1),0.0]
    r1,r2=random.uniform(0.05,0.3),random.uniform(0.05,0.3)
    Q=[random.uniform(-1,1),0.0,0.0]
    o=fillinwp2(p1,p2,Q,[1.0,0.0,0.0],r1,r2)
    if not o[0]: continue
    cnt['n']+=1
    o2=fillinwp2(p1,p2,[Q[0]+0.37,0.0,0.0],[1.0,0.0,0.0],r1,r2); cnt['Qx']+=o2[1:]==o[1:]
    o3=fillinwp2(p1,p2,Q,[-1.0,0.0,0.0],r1,r2); cnt['negD']+=o3[1:]==o[1:]
    o4=fillinwp2(p1,p2,Q,[3.0,0.0,0.0],r1,r2); cnt['3D']+=o4[1:]==o[1:]
print(cnt)
