# Sphere2D::FillInWP: where is it ill-conditioned? |answer(D) - answer(-D)| against geometry
import sys, random, math
sys.path.insert(0,'/work/main/reference_data/esys/findings/fillin')
from oracle import fillinwp2
random.seed(12)
rows=[]
for _ in range(300):
    p1=[random.uniform(-1,1),random.uniform(0.3,1),0.0]; p2=[random.uniform(-1,1),random.uniform(0.3,1),0.0]
    r1,r2=random.uniform(0.05,0.3),random.uniform(0.05,0.3)
    Q=[random.uniform(-1,1),0.0,0.0]
    a=fillinwp2(p1,p2,Q,[1.0,0.0,0.0],r1,r2); b=fillinwp2(p1,p2,Q,[-1.0,0.0,0.0],r1,r2)
    if not (a[0] and b[0]): continue
    diff=max(abs(a[2]-b[2]),abs(a[1][0]-b[1][0]),abs(a[1][1]-b[1][1]))
    k=abs((p1[1]+r1)-(p2[1]+r2)); dy=abs(p1[1]-p2[1]); dx=abs(p1[0]-p2[0]); dr=abs(r1-r2)
    rows.append((diff,k,dy,dx,dr,a[2]))
rows.sort()
print('largest differences: diff, |k1-k2|, |dy|, |dx|, |r1-r2|, r')
for r in rows[-8:]: print(['%.2e'%x for x in r])
print('smallest:')
for r in rows[:4]: print(['%.2e'%x for x in r])
import statistics
for name,i in (('|k1-k2|',1),('|dy|',2),('|dx|',3),('|r1-r2|',4)):
    top=[r[i] for r in rows[-30:]]; rest=[r[i] for r in rows[:-30]]
    print(name,'median among 30 worst %.3f, among the rest %.3f'%(statistics.median(top),statistics.median(rest)))
