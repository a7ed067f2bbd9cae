from fractions import Fraction as F
import math
for p1,p2,r1,r2 in (((0.46875,0.5),(0.421875,0.4375),0.203125,0.125),((-0.09375,0.671875),(-0.140625,0.609375),0.171875,0.09375),((-0.140625,0.453125),(-0.09375,0.515625),0.25,0.328125)):
    u1,v1=map(F,p1);u2,v2=map(F,p2);r1=F(r1);r2=F(r2)
    k1=v1+r1;k2=v2+r2;c1=u1*u1+v1*v1-r1*r1;c2=u2*u2+v2*v2-r2*r2
    A=k2-k1;B=-2*(k2*u1-k1*u2);C=k2*c1-k1*c2
    disc=B*B-4*A*C
    print('disc',float(disc),float(B*B), 'A',float(A))
    for sg in (-1,1):
        x=(-B+sg*math.sqrt(disc))/(2*A); r=(x*x-2*u1*x+c1)/(2*k1)
        print('  x %.6f r %.6f'%(float(x),float(r)))
    # also r-quadratic from FillIn style (x = al + be r)
    al=(c1-c2)/(2*(u1-u2)); be=-(k1-k2)/(u1-u2)
    w=al-u1; a=be*be; b=2*be*w-2*v1-2*r1; c=w*w+v1*v1-r1*r1
    print('  rq disc',float(b*b-4*a*c), float(b*b),'a',float(a))
