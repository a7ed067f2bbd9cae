import pickle, math
from fractions import Fraction as Fr
from uinf import S, nx, run
for P,rs,o in S[2][:120]:
    (x1,y1),(x2,y2),(x3,y3)=P; r1,r2,r3=rs
    n=[x*x+y*y for x,y in P]; e0=0.5*(n[1]-n[0])
    f0=0.5*((n[2]-n[0])-(r3*r3-r1*r1))
    ks=[k for k in range(-16,17) if run(P,rs,e0,nx(f0,k))==(o[2],tuple(o[1][:2]))]
    if 0 in ks: continue
    u=math.ulp(f0)
    ex=(Fr(n[2])-Fr(n[0])-(Fr(r3)**2-Fr(r1)**2))/2
    print(ks,'exact-f0 %+.2f ulp'%float((ex-Fr(f0))/Fr(u)),' f0 %.4g dn %.4g r3^2-r1^2 %.4g'%(f0,n[2]-n[0],r3*r3-r1*r1))
