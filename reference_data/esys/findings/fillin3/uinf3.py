# odd-radius-3 cases: which single intermediate, moved by a few ulp, makes (r, M) fit?
import pickle, math
from ucand import solve, dot
S=pickle.load(open('upe.pkl','rb'))
def nx(v,k):
    for _ in range(abs(k)): v=math.nextafter(v,math.inf if k>0 else -math.inf)
    return v
def run(P,rs,pert):
    (x1,y1),(x2,y2),(x3,y3)=P; r1,r2,r3=rs
    g=lambda name,v: nx(v,pert[1]) if pert[0]==name else v
    n=[x*x+y*y for x,y in P]
    ax,ay,cx,cy=x2-x1,y2-y1,x3-x1,y3-y1
    e0=0.5*(n[1]-n[0]); f0=g('f0',0.5*((n[2]-n[0])-(r3*r3-r1*r1)))
    e1=r1-r2; f1=g('f1',r1-r3)
    D=ax*cy-ay*cx; DD=D*D
    N0=(g('N0x',e0*cy-ay*f0),g('N0y',ax*f0-e0*cx)); N1=(g('N1x',e1*cy-ay*f1),g('N1y',ax*f1-e1*cx))
    qa=g('qa',N1[0]*N1[0]/DD+N1[1]*N1[1]/DD-1.0)
    qb=g('qb',2.0*dot(N0,N1)/DD-2.0*dot(P[2],N1)/D-2.0*r3)
    qc=g('qc',dot(N0,N0)/DD+(n[2]-2.0*dot(P[2],N0)/D)-r3*r3)
    R=solve(qa,qb,qc)
    if R is None: return None
    return R,(N0[0]/D+N1[0]*R/D,N0[1]/D+N1[1]*R/D)
names=['f0','f1','N0x','N0y','N1x','N1y','qa','qb','qc']
fit={k:0 for k in names}; base=0
for P,rs,o in S[2]:
    want=(o[2],tuple(o[1][:2]))
    if run(P,rs,('',0))==want: base+=1; continue
    for nm in names:
        if any(run(P,rs,(nm,k))==want for k in range(-8,9) if k): fit[nm]+=1
print('base',base,'of',len(S[2]),'; mismatches fixed by moving one intermediate:',fit)
