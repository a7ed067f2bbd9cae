# Check candidate in-frame solvers against fillinwp2d_vectors.txt (frame: origin Q, axis D/|D|,
# v = |n.(p-Q)|; M = Q + x*Dhat + r*nhat*side).
import sys, math
sys.path.insert(0,'/work/main/reference_data/esys/findings/fillin2')
from vec import load
sq=math.sqrt
def frame(p,Q,Dh,nh):
    d=(p[0]-Q[0],p[1]-Q[1]); return (d[0]*Dh[0]+d[1]*Dh[1], d[0]*nh[0]+d[1]*nh[1])
def naive(P1,P2,r1,r2):
    (u1,v1),(u2,v2)=P1,P2
    n1=u1*u1+v1*v1; n2=u2*u2+v2*v2
    h=(n2-r2*r2)-(n1-r1*r1); kk=(v2+r2)-(v1+r1)
    al=h/(2*kk); be=-(u2-u1)/kk
    u,v,rr=u2,v2,r2
    A=1.0+be*be-be*be; B=2.0*(be*(al-v)-u)-2.0*be*(al+rr); C=u*u+(al-v)*(al-v)-(al+rr)*(al+rr)
    d=B*B-4*A*C
    if not d>=0: return None
    s=sq(d); out=[(al+be*x,x) for x in ((-B-s)/(2*A),(-B+s)/(2*A)) if al+be*x>0]
    return min(out) if out else None
def xquad(P1,P2,r1,r2):
    (u1,v1),(u2,v2)=P1,P2
    k1=v1+r1;k2=v2+r2;c1=u1*u1+v1*v1-r1*r1;c2=u2*u2+v2*v2-r2*r2
    h=c2-c1; ax=u2-u1; kk=k2-k1
    A=kk; B=-2*u1*kk+2*k1*ax; C=kk*c1-k1*h
    d=B*B-4*A*C
    if not d>=0: return None
    s=sq(d); out=[((h-2*ax*x)/(2*kk),x) for x in ((-B-s)/(2*A),(-B+s)/(2*A))]
    out=[o for o in out if o[0]>0]
    return min(out) if out else None
rows=load('fillinwp2d')
for name,f in (('naive-xparam',naive),('x-quadratic',xquad)):
    both=rm=allm=okag=0; my=0
    for kind,i,ok,o in rows:
        p1=(i[0],i[1]);p2=(i[3],i[4]);Q=(i[6],i[7]);Dv=(i[9],i[10]);r1=i[12];r2=i[13]
        L=sq(Dv[0]*Dv[0]+Dv[1]*Dv[1]); Dh=(Dv[0]/L,Dv[1]/L); nh=(-Dh[1],Dh[0])
        P1=frame(p1,Q,Dh,nh);P2=frame(p2,Q,Dh,nh)
        side=1.0 if P1[1]>=0 else -1.0
        P1=(P1[0],side*P1[1]);P2=(P2[0],side*P2[1])
        try: c=f(P1,P2,r1,r2)
        except ZeroDivisionError: c=None
        if ok: my+=o[1]==o[1]
        if c and ok:
            both+=1; rm+=c[0]==o[3]
            M=(Q[0]+c[1]*Dh[0]+side*c[0]*nh[0],Q[1]+c[1]*Dh[1]+side*c[0]*nh[1])
            allm+=(c[0]==o[3] and M==(o[0],o[1]))
    print(name,'both ok',both,'r bit-equal',rm,'r and M',allm)
