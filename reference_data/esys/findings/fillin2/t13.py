exec(open('t12.py').read().split('print(pts)')[0])
from fractions import Fraction as Fr
for e in range(1046,1068):
    q=[list(p) for p in pts]; q[2][0]=2.0**-e
    o=fillin3(*q,rr,rr,rr,rr)
    z=o[1][2]
    f=Fr(z).limit_denominator(2**(1074-e+2))
    cu=2**(1074-e)
    print(e,z,f, float(f)==z, f.denominator/cu, f.numerator/cu)
