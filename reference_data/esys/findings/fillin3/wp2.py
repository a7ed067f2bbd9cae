# Sphere2D::FillInWP(p1, p2, Q, D, r1, r2): candidates in the style of the exact FillIn recipe
import sys, math, itertools
sys.path.insert(0,'../fillin2')
from vec import load
rows=[]
for kind,i,ok,o in load('fillinwp2d'):
    rows.append((kind,(i[0],i[1]),(i[3],i[4]),(i[6],i[7]),(i[9],i[10]),i[12],i[13],ok,o))
def cand(p1,p2,Q,Dv,r1,r2,nv,sv,refv,gv):
    n1=p1[0]*p1[0]+p1[1]*p1[1]; n2=p2[0]*p2[0]+p2[1]*p2[1]
    a=(p2[0]-p1[0],p2[1]-p1[1])
    e0=0.5*((n2-(r2*r2-r1*r1))-n1); e1=r1-r2
    if nv==0: n=(-Dv[1],Dv[0])
    else: n=(Dv[1],-Dv[0])
    L=math.sqrt(n[0]*n[0]+n[1]*n[1])
    if gv==0:   # normalised normal, rhs n.Q + s r
        n=(n[0]/L,n[1]/L); g0=n[0]*Q[0]+n[1]*Q[1]; g1=1.0
    elif gv==1: # unnormalised, rhs n.Q + s r |n|
        g0=n[0]*Q[0]+n[1]*Q[1]; g1=L
    elif gv==2: # normalised, rhs relative n.(Q-p1) + n.p1
        n=(n[0]/L,n[1]/L); g0=n[0]*(Q[0]-p1[0])+n[1]*(Q[1]-p1[1])+(n[0]*p1[0]+n[1]*p1[1]); g1=1.0
    # side: the sign making the first disc's side positive
    side=(n[0]*(p1[0]-Q[0])+n[1]*(p1[1]-Q[1]))
    if sv==0: s=1.0 if side>=0 else -1.0
    elif sv==1: s=1.0
    else: s=-1.0
    g1=s*g1
    D=a[0]*n[1]-a[1]*n[0]; DD=D*D
    N0=(e0*n[1]-a[1]*g0,a[0]*g0-e0*n[0]); N1=(e1*n[1]-a[1]*g1,a[0]*g1-e1*n[0])
    pr,rr,nr=(p2,r2,n2) if refv==1 else (p1,r1,n1)
    dot=lambda u,v:u[0]*v[0]+u[1]*v[1]
    qa=N1[0]*N1[0]/DD+N1[1]*N1[1]/DD-1.0
    qb=2.0*dot(N0,N1)/DD-2.0*dot(pr,N1)/D-2.0*rr
    qc=dot(N0,N0)/DD+(nr-2.0*dot(pr,N0)/D)-rr*rr
    disc=qb*qb-4.0*qa*qc
    if not disc>=0: return None
    sq=math.sqrt(disc)
    rts=[x for x in ((-qb-sq)/(2.0*qa),(-qb+sq)/(2.0*qa)) if x>0 and math.isfinite(x)]
    if not rts: return None
    R=min(rts)
    return R,(N0[0]/D+N1[0]*R/D,N0[1]/D+N1[1]*R/D)
for nv,sv,refv,gv in itertools.product((0,1),(0,1,2),(0,1),(0,1,2)):
    okag=both=rm=am=0
    for kind,p1,p2,Q,Dv,r1,r2,ok,o in rows:
        c=cand(p1,p2,Q,Dv,r1,r2,nv,sv,refv,gv)
        okag+=(c is not None)==bool(ok)
        if c and ok:
            both+=1; rm+=c[0]==o[3]; am+=(c[0]==o[3] and c[1]==(o[0],o[1]))
    print(nv,sv,refv,gv,'okagree',okag,'both',both,'r',rm,'all',am,flush=True)
