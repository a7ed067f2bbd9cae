"""FillIn-style output M = N0/det + N1*z/det (N0=(0,e0), N1=(det,-A.x), det=A.y) with the transplant root z; X and Y lines"""
import pickle, collections, math, sys
from yc import ycand
D = pickle.load(open('/tmp/f9/yex.pkl','rb'))
st=collections.Counter()
def transplant(P1,P2,r1,r2,nvec):
    a=(P2[0]-P1[0],P2[1]-P1[1]); n1=P1[0]**2+P1[1]**2; n2=P2[0]**2+P2[1]**2
    e0=0.5*(((n2-n1)-r2*r2)+r1*r1); e1=r1-r2; Ax=a[0]-e1*nvec[0]; Ay=a[1]-e1*nvec[1]
    Y0=e0/Ay; Y1=-Ax/Ay
    V0=(0.0,Y0); V1=(1.0,Y1); R0=nvec[1]*Y0; R1=nvec[0]+nvec[1]*Y1
    W=(-P2[0],Y0-P2[1]); S=R0+r2
    qa=(1.0+Y1*Y1)-R1*R1; qb=2*(W[0]+W[1]*Y1)-2*S*R1; qc=(Y0*Y0+(n2-2*(P2[1]*Y0)))-S*S
    if qa==0: zs=[-qc/qb]
    else:
        d=qb*qb-4*qa*qc
        if d<0: return None
        s=math.sqrt(d); zs=[(-qb-s)/(2*qa),(-qb+s)/(2*qa)]
    best=None
    for z in zs:
        r=R0+R1*z
        if r>0 and (best is None or r<best[1]): best=(z,r)
    if best is None: return None
    z=best[0]
    return z,e0,Ax,Ay,Y0,Y1
for (cl,yc), L in D.items():
    for c, res in L[:1500]:
        u1, v1, u2, v2, r1, r2, X, R, o = c
        for ln in 'XY':
            if ln=='X': P1=(u1,v1);P2=(u2,v2);nv=(0.0,1.0)
            else: P1=(v1,u1);P2=(v2,u2);nv=(1.0,0.0)
            t=transplant(P1,P2,r1,r2,nv)
            if t is None: continue
            z,e0,Ax,Ay,Y0,Y1=t
            Mx=(Ay*z)/Ay; My=e0/Ay+(-Ax*z)/Ay
            My2=e0/Ay+((-Ax)/Ay)*z
            for sg in (1.0,-1.0):
                ol=res[ln,sg]
                if not ol[0]: continue
                k='%s %s/%s '%(ln,cl,yc); st[k+'n']+=1
                st[k+'Mx']+= Mx==ol[1][0]; st[k+'My']+= My==ol[1][1]; st[k+'both']+= Mx==ol[1][0] and My==ol[1][1]
for k in sorted(st): print(k, st[k])
