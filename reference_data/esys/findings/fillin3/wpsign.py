# Sphere2D::FillInWP: D = (1,0) against D = (-1,0), discs above the line y = 0
import sys, random
sys.path.insert(0,'/work/main/reference_data/esys/findings/fillin')
from oracle import fillinwp2
random.seed(2)
from collections import Counter
c=Counter(); diffs=[]
for _ in range(200):
    p1=[random.uniform(-1,1),random.uniform(0.3,1),0.0]; p2=[random.uniform(-1,1),random.uniform(0.3,1),0.0]
    r1,r2=random.uniform(0.05,0.3),random.uniform(0.05,0.3)
    Q=[random.uniform(-1,1),0.0,0.0]
    a=fillinwp2(p1,p2,Q,[1.0,0.0,0.0],r1,r2); b=fillinwp2(p1,p2,Q,[-1.0,0.0,0.0],r1,r2)
    c[(a[0],b[0])]+=1
    if a[0] and b[0]: diffs.append(max(abs(a[2]-b[2]),abs(a[1][0]-b[1][0]),abs(a[1][1]-b[1][1])))
    if a[0] and b[0] and abs(a[1][1]-a[2])>1e-9: c['notangent']+=1
print(c, max(diffs), sorted(diffs)[len(diffs)//2])
# same with the discs BELOW the line
c=Counter()
for _ in range(200):
    p1=[random.uniform(-1,1),-random.uniform(0.3,1),0.0]; p2=[random.uniform(-1,1),-random.uniform(0.3,1),0.0]
    r1,r2=random.uniform(0.05,0.3),random.uniform(0.05,0.3)
    Q=[random.uniform(-1,1),0.0,0.0]
    a=fillinwp2(p1,p2,Q,[1.0,0.0,0.0],r1,r2); b=fillinwp2(p1,p2,Q,[-1.0,0.0,0.0],r1,r2)
    c[(a[0],b[0])]+=1
print('below',c)
