# odd-radius-3 cases: search f0 (the p3 row's constant) within +-16 ulp so that r and M match
import pickle, math
from ucand import solve, dot
S=pickle.load(open('upe.pkl','rb'))
def nx(v,k):
    for _ in range(abs(k)): v=math.nextafter(v,math.inf if k>0 else -math.inf)
    return v
def run(P,rs,e0,f0):
    (x1,y1),(x2,y2),(x3,y3)=P; r1,r2,r3=rs
    n=[x*x+y*y for x,y in P]
    ax,ay,cx,cy=x2-x1,y2-y1,x3-x1,y3-y1
    e1=r1-r2; f1=r1-r3
    D=ax*cy-ay*cx; DD=D*D
    N0=(e0*cy-ay*f0,ax*f0-e0*cx); N1=(e1*cy-ay*f1,ax*f1-e1*cx)
    qa=N1[0]*N1[0]/DD+N1[1]*N1[1]/DD-1.0
    qb=2.0*dot(N0,N1)/DD-2.0*dot(P[2],N1)/D-2.0*r3
    qc=dot(N0,N0)/DD+(n[2]-2.0*dot(P[2],N0)/D)-r3*r3
    R=solve(qa,qb,qc)
    if R is None: return None
    return R,(N0[0]/D+N1[0]*R/D,N0[1]/D+N1[1]*R/D)
from collections import Counter
hist=Counter(); nf=0
for P,rs,o in S[2]:
    (x1,y1),(x2,y2),(x3,y3)=P; r1,r2,r3=rs
    n=[x*x+y*y for x,y in P]
    e0=0.5*(n[1]-n[0]); f0=0.5*((n[2]-n[0])-(r3*r3-r1*r1))
    ks=[k for k in range(-16,17) if run(P,rs,e0,nx(f0,k))==(o[2],tuple(o[1][:2]))]
    if not ks: nf+=1
    hist[tuple(ks)]+=1
print('no f0 fits:',nf,'of',len(S[2])); print(hist.most_common(12))
