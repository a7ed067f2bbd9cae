import sys, random, math
sys.path.insert(0,'/work/main/reference_data/esys/findings/fillin')
from oracle import fillin2
from fractions import Fraction as Fr
random.seed(1)
cases=[]
while len(cases)<400:
    p1=[random.randint(-8,8)/8,random.randint(-8,8)/8]
    a,b,c,d=[random.randint(-12,12)/8 for _ in range(4)]
    det=a*d-b*c
    if det==0 or (abs(det)*64)%1 or math.log2(abs(det))%1: continue
    p2=[p1[0]+a,p1[1]+b]; p3=[p1[0]+c,p1[1]+d]
    rs=[random.randint(1,16)/32 for _ in range(3)]
    o=fillin2(p1+[0.0],p2+[0.0],p3+[0.0],*rs)
    if o[0]: cases.append((p1,p2,p3,rs,o))
import pickle; pickle.dump(cases,open('d2.pkl','wb'))
def cand(p1,p2,p3,rs,root):
    P=[p1,p2,p3]; r1=rs[0]
    a,b=p2[0]-p1[0],p2[1]-p1[1]; c,d=p3[0]-p1[0],p3[1]-p1[1]
    n=[x[0]*x[0]+x[1]*x[1] for x in P]
    e0=0.5*((n[1]-n[0])-(rs[1]**2-r1*r1)); f0=0.5*((n[2]-n[0])-(rs[2]**2-r1*r1))
    e1=r1-rs[1]; f1=r1-rs[2]
    det=a*d-b*c
    A=[(e0*d-b*f0)/det,(a*f0-e0*c)/det]; B=[(e1*d-b*f1)/det,(a*f1-e1*c)/det]
    u=[A[0]-p1[0],A[1]-p1[1]]
    qa=B[0]*B[0]+B[1]*B[1]-1.0; qb=2.0*(u[0]*B[0]+u[1]*B[1]-r1); qc=u[0]*u[0]+u[1]*u[1]-r1*r1
    disc=qb*qb-4*qa*qc
    if disc<0: return None
    s=math.sqrt(disc)
    if root=='std': rts=[(-qb-s)/(2*qa),(-qb+s)/(2*qa)]
    elif root=='stable':
        qq=-0.5*(qb+math.copysign(s,qb)); rts=[qq/qa,qc/qq]
    elif root=='half':
        h=qb/2; s=math.sqrt(h*h-qa*qc); rts=[(-h-s)/qa,(-h+s)/qa]
    rts=[x for x in rts if x>0]
    if not rts: return None
    R=min(rts); return [A[0]+B[0]*R,A[1]+B[1]*R,R], (A,B,qa,qb,qc)
for root in ('std','stable','half'):
    m=[0,0,0]
    for p1,p2,p3,rs,o in cases:
        x=cand(p1,p2,p3,rs,root)
        if x is None: continue
        x=x[0]
        m[0]+=x[2]==o[2]; m[1]+=(x[0]==o[1][0] and x[1]==o[1][1]); m[2]+=all([x[2]==o[2],x[0]==o[1][0],x[1]==o[1][1]])
    print(root,m,len(cases))
# exactness check: are A,B,q exact?
