"""X line du=0 u!=0: library x and transplant x vs the exact root (units 2^-52); also lib(D-) mirrored"""
import sys, pickle, math, collections; sys.path.insert(0,'../fillin')
from oracle import fillinwp2
from fractions import Fraction as F
from decimal import Decimal, getcontext
getcontext().prec=60
cases = pickle.load(open('/tmp/f7/du0u.pkl','rb'))
n=0
for cs in cases[:40]:
    u1, v1, u2, v2, r1, r2, o, o0 = cs
    ok,x,y,r = o
    n1=u1*u1+v1*v1; n2=u2*u2+v2*v2
    e0=0.5*(((n2-n1)-r2*r2)+r1*r1); kk=(v2-v1)-(r1-r2)
    Y0=e0/kk; S=Y0+r1
    qc=(Y0*Y0+(n1-2*(v1*Y0)))-S*S; qb=-2*u1; d=qb*qb-4*qc; s=math.sqrt(d); xt=(-qb-s)/2
    # exact (with exact Y0 = e0e/kk)
    e0e=((F(u2)**2+F(v2)**2)-(F(u1)**2+F(v1)**2)-F(r2)**2+F(r1)**2)/2; Y0e=e0e/F(kk)
    W=(Y0e+F(r1))**2-(Y0e-F(v1))**2
    xe=Decimal(u1)-Decimal(W.numerator).sqrt()/Decimal(W.denominator).sqrt()
    b=fillinwp2([u1,v1,0],[u2,v2,0],[0,0,0],[-1,0,0],r1,r2)
    print('u1 %+.3f  lib %+8.2f  libD- %+8.2f  T %+8.2f   (x-xe)*2^52   x %.3f'%(u1, float((Decimal(x)-xe)*2**52), float((Decimal(b[1][0])-xe)*2**52), float((Decimal(xt)-xe)*2**52), x))
