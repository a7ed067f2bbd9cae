# Sphere2D::FillInWP: the 'two parabolas' formulation in the line's frame (t along D, h across)
import sys, math, itertools
sys.path.insert(0,'../fillin2')
from vec import load
rows=[(k,(i[0],i[1]),(i[3],i[4]),(i[6],i[7]),(i[9],i[10]),i[12],i[13],ok,o) for k,i,ok,o in load('fillinwp2d')]
def cand(p1,p2,Q,Dv,r1,r2,var):
    L=math.sqrt(Dv[0]*Dv[0]+Dv[1]*Dv[1]); d=(Dv[0]/L,Dv[1]/L)
    n=(-d[1],d[0]) if var[0]==0 else (d[1],-d[0])
    P=[p1,p2]; R=[r1,r2]
    t=[(p[0]-Q[0])*d[0]+(p[1]-Q[1])*d[1] for p in P]
    h=[(p[0]-Q[0])*n[0]+(p[1]-Q[1])*n[1] for p in P]
    if var[1]==1 and h[0]<0: h=[-x for x in h]; n=(-n[0],-n[1])
    k=[h[i]+R[i] for i in range(2)]; c=[h[i]*h[i]-R[i]*R[i] for i in range(2)]
    qa=k[1]-k[0]; qb=-2.0*(k[1]*t[0]-k[0]*t[1]); qc=k[1]*(t[0]*t[0]+c[0])-k[0]*(t[1]*t[1]+c[1])
    if qa==0: return None
    disc=qb*qb-4.0*qa*qc
    if not disc>=0: return None
    s=math.sqrt(disc); best=None
    for T in ((-qb-s)/(2.0*qa),(-qb+s)/(2.0*qa)):
        H=((T-t[0])*(T-t[0])+c[0])/(2.0*k[0])
        r=abs(H)
        if r>0 and (best is None or r<best[0]): best=(r,T,H)
    if best is None: return None
    r,T,H=best
    return r,(Q[0]+T*d[0]+H*n[0],Q[1]+T*d[1]+H*n[1])
for var in itertools.product((0,1),(0,1)):
    okag=both=rm=am=0; close=0
    for kind,p1,p2,Q,Dv,r1,r2,ok,o in rows:
        c=cand(p1,p2,Q,Dv,r1,r2,var)
        okag+=(c is not None)==bool(ok)
        if c and ok:
            both+=1; rm+=c[0]==o[3]; am+=(c[0]==o[3] and c[1]==(o[0],o[1])); close+=abs(c[0]-o[3])<1e-9
    print(var,'okagree',okag,'both',both,'close',close,'r',rm,'all',am,flush=True)
