"""the two 'ab' D- failures: roots, r, decision details"""
import sys, math; sys.path.insert(0,'../fillin'); sys.path.insert(0,'../fillin8')
from oracle import fillinwp2
from fractions import Fraction as F
cases=[(0.234375, 0.828125, 0.515625, 1.140625, 0.296875, 0.265625),(-0.40625, 1.296875, -0.34375, 1.390625, 0.265625, 0.296875)]
for u1,v1,u2,v2,r1,r2 in cases:
    for s in (1,-1):
        P1=(s*u1,v1); P2=(s*u2,v2)
        a=(P2[0]-P1[0],P2[1]-P1[1]); n1=P1[0]**2+P1[1]**2; n2=P2[0]**2+P2[1]**2
        e0=0.5*(((n2-n1)-r2*r2)+r1*r1); e1=r1-r2; Ax=a[0]; Ay=a[1]-e1
        Y0=e0/Ay; Y1=-Ax/Ay
        W=(-P2[0],Y0-P2[1]); S=Y0+r2
        qa=(1+Y1*Y1)-Y1*Y1; qb=2*(W[0]+W[1]*Y1)-2*S*Y1; qc=(Y0*Y0+(n2-2*(P2[1]*Y0)))-S*S
        d=qb*qb-4*qa*qc; sq=math.sqrt(d) if d>=0 else float('nan')
        xs=[(-qb-sq)/(2*qa),(-qb+sq)/(2*qa)]
        print('s',s,'Y0',Y0,'Y1',Y1,'qa',qa,'qb',qb,'qc',qc,'d',d,'xs',xs,'rs',[Y0+Y1*x for x in xs])
        for D in ((1,0,0),(-1,0,0)):
            print('    lib D',D, fillinwp2([P1[0],P1[1],0],[P2[0],P2[1],0],[0,0,0],list(D),r1,r2))
