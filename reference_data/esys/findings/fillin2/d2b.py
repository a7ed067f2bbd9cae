import sys, random, math, pickle
sys.path.insert(0,'/work/main/reference_data/esys/findings/fillin')
from oracle import fillin2
random.seed(2)
T1=[];T2=[]
while len(T1)<400:
    p1=[random.randint(-8,8)/8,random.randint(-8,8)/8]
    a,b,c,d=[random.randint(-12,12)/8 for _ in range(4)]
    det=a*d-b*c
    if det==0 or math.log2(abs(det))%1: continue
    p2=[p1[0]+a,p1[1]+b]; p3=[p1[0]+c,p1[1]+d]
    rs=[random.uniform(0.05,0.5) for _ in range(3)]
    o=fillin2(p1+[0.0],p2+[0.0],p3+[0.0],*rs)
    if o[0]: T1.append((p1,p2,p3,rs,o))
while len(T2)<400:
    P=[[random.uniform(-1,1),random.uniform(-1,1)] for _ in range(3)]
    rs=[random.randint(1,16)/32 for _ in range(3)]
    o=fillin2(P[0]+[0.0],P[1]+[0.0],P[2]+[0.0],*rs)
    if o[0]: T2.append((P[0],P[1],P[2],rs,o))
pickle.dump((T1,T2),open('d2b.pkl','wb'))
