"""Y-line random decision misses of final9"""
import sys, random
sys.path.insert(0,'../fillin')
from oracle import fillinwp2
from final9 import fillinwp2d as wp
random.seed(9)
def g(a,b,k=256): return round(random.uniform(a,b)*k)/k
for it in range(1500):
    u1,u2=g(-2,2),g(-2,2); r1,r2=g(0.3,1.5),g(0.3,1.5); v1=g(-2.5,2.5); v2=g(-2.5,2.5)
    for lab,p1,p2,Dv in (('Y',[v1,u1],[v2,u2],[0.0,1.0]),('Y',[v1,u1],[v2,u2],[0.0,-1.0]),('X',[u1,v1],[u2,v2],[1.0,0.0]),('X',[u1,v1],[u2,v2],[-1.0,0.0])):
        ol=fillinwp2(p1+[0.0],p2+[0.0],[0.0,0.0,0.0],Dv+[0.0],r1,r2)
        m=wp(p1,p2,[0.0,0.0],Dv,r1,r2)
        if (m is not None)!=ol[0]: print(lab,Dv,'p1',p1,'p2',p2,'r',r1,r2,'lib',ol,'model',m)
