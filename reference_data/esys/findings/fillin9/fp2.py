"""X-line fingerprint: intermediates of the transplant, and r-from-scaled-quadratic variants"""
import math
u1,v1,r1,u2,v2,r2 = 2.25,1.828125,1.546875,-1.3125,2.140625,0.921875
for s in (1,-1):
    P1=(s*u1,v1); P2=(s*u2,v2)
    a=(P2[0]-P1[0],P2[1]-P1[1]); n1=P1[0]*P1[0]+P1[1]*P1[1]; n2=P2[0]*P2[0]+P2[1]*P2[1]
    e0=0.5*(((n2-n1)-r2*r2)+r1*r1); e1=r1-r2
    Ax=a[0]; Ay=a[1]-e1
    Y0=e0/Ay; Y1=-Ax/Ay
    for P,rq in ((P1,r1),(P2,r2)):
        W=(-P[0],Y0-P[1]); S=Y0+rq; R1=Y1
        qa=(1+Y1*Y1)-R1*R1; qb=2*(W[0]+W[1]*Y1)-2*S*R1; qc=(Y0*Y0+((P[0]*P[0]+P[1]*P[1])-2*(P[1]*Y0)))-S*S
        d=qb*qb-4*qa*qc; sq=math.sqrt(d)
        xs=[(-qb-sq)/(2*qa),(-qb+sq)/(2*qa)]
        print('s',s,'Y0-al',(Y0-0.890625)*2**52,'Y1',Y1,'qa-1',(qa-1)*2**52,'qb',qb,'qc',qc,'xs',xs)
        # scaled r quadratic: w = y - Y0 = Y1 x: qa w^2 + qb*Y1 w + qc*Y1^2 = 0
        B=qb*Y1; C=qc*(Y1*Y1); d2=B*B-4*qa*C; s2=math.sqrt(d2)
        print('   w roots*2^52', [(-B-s2)/(2*qa)*2**52, (-B+s2)/(2*qa)*2**52])
