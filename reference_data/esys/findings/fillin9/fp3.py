"""X-line fingerprint: y from a y-quadratic (x eliminated), divided and scaled forms"""
import math
u1,v1,r1,u2,v2,r2 = 2.25,1.828125,1.546875,-1.3125,2.140625,0.921875
al=0.890625
def roots(qa,qb,qc):
    d=qb*qb-4*qa*qc
    if d<0: return None
    s=math.sqrt(d); return [(-qb-s)/(2*qa),(-qb+s)/(2*qa)]
for s in (1,-1):
    P1=(s*u1,v1); P2=(s*u2,v2)
    a=(P2[0]-P1[0],P2[1]-P1[1]); n1=P1[0]*P1[0]+P1[1]*P1[1]; n2=P2[0]*P2[0]+P2[1]*P2[1]
    e0=0.5*(((n2-n1)-r2*r2)+r1*r1); e1=r1-r2
    Ax=a[0]; Ay=a[1]-e1
    X0=e0/Ax; X1=-Ay/Ax
    for P,rq in ((P1,r1),(P2,r2)):
        # M = (X0 + X1 y, y), r = y
        U0=(X0,0.0); U1=(X1,1.0); W=(U0[0]-P[0],-P[1]); S=rq; R1=1.0
        qa=(X1*X1+1.0)-R1*R1; qb=2*(W[0]*X1+W[1])-2*S*R1; qc=((X0*X0)+((P[0]*P[0]+P[1]*P[1])-2*(P[0]*X0)))-S*S
        rs=roots(qa,qb,qc)
        print('s',s,'divided y-quad', [ (y-al)*2**52 for y in rs])
        # scaled by Ax^2: x*Ax = e0 - Ay*y
        # (e0 - Ay y - Ax Px)^2 + Ax^2 (y - Py)^2 = Ax^2 (y + r)^2
        c0=e0-Ax*P[0]; AA=Ax*Ax
        qa=(Ay*Ay+AA)-AA; qb=(-2*Ay*c0 + AA*(-2*P[1])) - AA*2*rq; qc=(c0*c0 + AA*(P[1]*P[1])) - AA*(rq*rq)
        rs=roots(qa,qb,qc)
        print('s',s,'scaled y-quad', [ (y-al)*2**52 for y in rs])
