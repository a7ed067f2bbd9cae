# which expression gives an f0 inside the fitting set of uinf.py?
import pickle, math
from uinf import S, nx, run
F={'v0':lambda dn,n3,n1,r1,r3:0.5*(dn-(r3*r3-r1*r1)),
   'b':lambda dn,n3,n1,r1,r3:0.5*(dn-(r3-r1)*(r3+r1)),
   'b2':lambda dn,n3,n1,r1,r3:0.5*(dn-(r3+r1)*(r3-r1)),
   'c':lambda dn,n3,n1,r1,r3:0.5*dn-0.5*(r3*r3-r1*r1),
   'd':lambda dn,n3,n1,r1,r3:0.5*((dn+r1*r1)-r3*r3),
   'f':lambda dn,n3,n1,r1,r3:0.5*((dn-r3*r3)+r1*r1),
   'g':lambda dn,n3,n1,r1,r3:0.5*((n3-r3*r3)-(n1-r1*r1)),
   'k':lambda dn,n3,n1,r1,r3:0.5*dn+(r1-r3)*(0.5*(r1+r3)),
   'k2':lambda dn,n3,n1,r1,r3:0.5*dn+0.5*((r1-r3)*(r1+r3)),
   'k3':lambda dn,n3,n1,r1,r3:0.5*(dn+(r1-r3)*(r1+r3)),
   'k4':lambda dn,n3,n1,r1,r3:0.5*(dn+(r1+r3)*(r1-r3)),
   'm':lambda dn,n3,n1,r1,r3:0.5*(dn+(r1*r1-r3*r3)),
   'p':lambda dn,n3,n1,r1,r3:0.5*(n3-(n1+r3*r3-r1*r1)),
   'q':lambda dn,n3,n1,r1,r3:0.5*((n3-r3*r3)-n1+r1*r1),
   's':lambda dn,n3,n1,r1,r3:(dn-(r3*r3-r1*r1))/2,
   't':lambda dn,n3,n1,r1,r3:0.5*(dn-r3*r3+r1*r1),
}
cnt={k:0 for k in F}
for P,rs,o in S[2]:
    (x1,y1),(x2,y2),(x3,y3)=P; r1,r2,r3=rs
    n=[x*x+y*y for x,y in P]; e0=0.5*(n[1]-n[0])
    for k,f in F.items():
        f0=f(n[2]-n[0],n[2],n[0],r1,r3)
        cnt[k]+=run(P,rs,e0,f0)==(o[2],tuple(o[1][:2]))
print(sorted(cnt.items(),key=lambda kv:-kv[1]))
