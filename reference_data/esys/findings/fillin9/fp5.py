"""Y-line fingerprint: y candidates (target D+: -12*2^-52, D-: +8*2^-52)"""
import math
u1,v1,r1,u2,v2,r2 = 2.25,1.828125,1.546875,-1.3125,2.140625,0.921875
P1=(v1,u1); P2=(v2,u2)
x=0.890625+152.5*2**-52   # lib x (D+)
xm=0.890625-107.5*2**-52  # lib x (D-)
a=(P2[0]-P1[0],P2[1]-P1[1]); n1=P1[0]*P1[0]+P1[1]*P1[1]; n2=P2[0]*P2[0]+P2[1]*P2[1]
e0=0.5*(((n2-n1)-r2*r2)+r1*r1); e1=r1-r2; Ax=a[0]-e1; Ay=a[1]
Y0=e0/Ay; Y1=-Ax/Ay; X0=e0/Ax; X1=-Ay/Ax
print('Y0',Y0,'Y1',Y1,'X0',X0,'X1',X1,'e0',e0,'Ax',Ax,'Ay',Ay)
def roots(qa,qb,qc):
    d=qb*qb-4*qa*qc
    if d<0: return [None,None]
    s=math.sqrt(d); return [(-qb-s)/(2*qa),(-qb+s)/(2*qa)]
for P,rq in ((P1,r1),(P2,r2)):
    # y free: M = (X0 + X1 y, y), r = M.x
    W=(X0-P[0],-P[1]); S=X0+rq; R1=X1
    qa=(X1*X1+1.0)-R1*R1; qb=2*(W[0]*X1+W[1])-2*S*R1; qc=((X0*X0)+((P[0]*P[0]+P[1]*P[1])-2*(P[0]*X0)))-S*S
    print('y-quad', [y*2**52 for y in roots(qa,qb,qc) if y is not None and abs(y)<1], 'qa',qa,'qb',qb,'qc',qc)
for xx,lab in ((x,'D+'),(xm,'D-')):
    print(lab,'row',(Y0+Y1*xx)*2**52,'cram',((e0-Ax*xx)/Ay)*2**52)
    for P,rq in ((P1,r1),(P2,r2)):
        arg=(xx+rq)*(xx+rq)-(xx-P[0])*(xx-P[0])
        print('   circ', (P[1]+math.sqrt(arg))*2**52, (P[1]-math.sqrt(arg))*2**52)
