"""6 decision cases: search for a linear/product combination that vanishes in the failing orientation only"""
from fractions import Fraction as F
import itertools
cases=[((-0.625, 1.25, -0.15625, 1.875, 0.3125, 0.46875),'+'),((-0.21875, 0.96875, -0.375, 0.46875, 0.59375, 0.3125),'+'),
((0.671875, 0.859375, 0.359375, 1.859375, 0.703125, 1.265625),'-'),((0.6875, 1.78125, 0.84375, 1.3125, 0.5625, 0.25),'-'),
((0.234375, 0.828125, 0.515625, 1.140625, 0.296875, 0.265625),'+'),((-0.40625, 1.296875, -0.34375, 1.390625, 0.265625, 0.296875),'+')]
def quants(u1,v1,u2,v2,r1,r2):
    kk=(v2+r2)-(v1+r1); du=u2-u1
    e0=((u2**2+v2**2)-(u1**2+v1**2)-r2**2+r1**2)/2
    Y0=e0/kk; Y1=-du/kk
    A=1; B=2*(-u2+(Y0-v2)*Y1)-2*(Y0+r2)*Y1; C=u2*u2+(Y0-v2)**2-(Y0+r2)**2
    disc=B*B-4*C
    # exact roots are rational here (perfect squares)
    import math
    s=F(math.isqrt(disc.numerator),1)/math.isqrt(disc.denominator) if False else None
    return dict(u1=u1,v1=v1,u2=u2,v2=v2,r1=r1,r2=r2,kk=kk,du=du,e0=e0,Y0=Y0,Y1=Y1,qb=B,qc=C)
rows=[]
for c,ok in cases:
    u1,v1,u2,v2,r1,r2=map(F,c)
    s = 1 if ok=='+' else -1      # orientation that succeeds with D+
    good=quants(s*u1,v1,s*u2,v2,r1,r2); bad=quants(-s*u1,v1,-s*u2,v2,r1,r2)
    rows.append((good,bad))
keys=list(rows[0][0].keys())
found=[]
for k1,k2 in itertools.combinations(keys,2):
    for a,b in ((1,1),(1,-1),(1,2),(2,1),(1,-2),(2,-1)):
        if all(a*bad[k1]+b*bad[k2]==0 for good,bad in rows) : found.append(('bad0',k1,a,k2,b, [a*good[k1]+b*good[k2]==0 for good,bad in rows]))
        if all(a*good[k1]+b*good[k2]==0 for good,bad in rows) : found.append(('good0',k1,a,k2,b))
for f in found: print(f)
for good,bad in rows: print({k:str(v) for k,v in bad.items()})
