"""the 6 decision-difference cases: exact geometry"""
from fractions import Fraction as F
import math
cases=[((-0.625, 1.25, -0.15625, 1.875, 0.3125, 0.46875),'+'),((-0.21875, 0.96875, -0.375, 0.46875, 0.59375, 0.3125),'+'),
((0.671875, 0.859375, 0.359375, 1.859375, 0.703125, 1.265625),'-'),((0.6875, 1.78125, 0.84375, 1.3125, 0.5625, 0.25),'-'),
((0.234375, 0.828125, 0.515625, 1.140625, 0.296875, 0.265625),'+'),((-0.40625, 1.296875, -0.34375, 1.390625, 0.265625, 0.296875),'+')]
for c,okside in cases:
    u1,v1,u2,v2,r1,r2=map(F,c)
    kk=(v2+r2)-(v1+r1); du=u2-u1
    e0=((u2**2+v2**2)-(u1**2+v1**2)-r2**2+r1**2)/2
    Y0=e0/kk; Y1=-du/kk
    # quadratic on disc2: (x-u2)^2 + (Y0+Y1 x - v2)^2 = (Y0 + Y1 x + r2)^2
    qa=1+Y1*Y1-Y1*Y1; W0=-u2; W1=Y0-v2; S=Y0+r2
    qb=2*(W0+W1*Y1)-2*S*Y1; qc=(Y0*Y0+(u2**2+v2**2-2*v2*Y0))-S*S
    d=qb*qb-4*qa*qc
    sd=math.sqrt(float(d))
    xs=[(-float(qb)-sd)/2/float(qa),(-float(qb)+sd)/2/float(qa)]
    # orient so the succeeding D is +: if okside=='-', mirror
    s = 1 if okside=='+' else -1
    print('ok with D%s'%okside, 'Y1',Y1,'Y0',Y0,'d',d,'xs(mirrored to ok=D+)',[s*x for x in xs],'rs',[float(Y0+Y1*F(x)) for x in xs],
          'u1,u2 (mirrored)',float(s*u1),float(s*u2),'du*s',float(s*du),'kk',kk)
