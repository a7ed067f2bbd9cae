# unequal radii, the centre given the library's r: right-hand side and combination variants (fillin5.md addendum)
import sys
sys.path.insert(0,'/work/main/reference_data/esys/findings/fillin5')
from common import *
E0={
 'A 0.5*((nj-(rj2-r12))-n1)': lambda nj,n1,rj,r1: 0.5*((nj-(rj*rj-r1*r1))-n1),
 'B 0.5*((nj-n1)-(rj2-r12))': lambda nj,n1,rj,r1: 0.5*((nj-n1)-(rj*rj-r1*r1)),
 'C 0.5*(nj-n1)-0.5*(rj2-r12)': lambda nj,n1,rj,r1: 0.5*(nj-n1)-0.5*(rj*rj-r1*r1),
 'D 0.5*(((nj-rj2)+r12)-n1)': lambda nj,n1,rj,r1: 0.5*(((nj-rj*rj)+r1*r1)-n1),
 'E 0.5*((nj-rj2)-(n1-r12))': lambda nj,n1,rj,r1: 0.5*((nj-rj*rj)-(n1-r1*r1)),
 'F 0.5*(nj-n1)+0.5*(r12-rj2)': lambda nj,n1,rj,r1: 0.5*(nj-n1)+0.5*(r1*r1-rj*rj),
}
def parts(ps,rs,k,e0f):
    p1=ps[0]; r1=rs[0]
    a=[[pj[i]-p1[i] for i in range(3)] for pj in ps[1:]]
    e0=[e0f(n2(pj),n2(p1),rj,r1) for pj,rj in zip(ps[1:],rs[1:])]
    e1=[r1-rj for rj in rs[1:]]
    u=(k+1)%3; w=(k+2)%3
    c2,c3,c4=a[0][u],a[1][u],a[2][u]
    P2=c3*c4;P3=c2*c4;P4=c2*c3
    R2=[x*P2 for x in a[0]]; R3=[x*P3 for x in a[1]]; R4=[x*P4 for x in a[2]]
    E3w=R3[w]-R2[w]; E4w=R4[w]-R2[w]; E3k=R3[k]-R2[k]; E4k=R4[k]-R2[k]
    D=E3k*E4w-E4k*E3w
    def N(b):
        b2,b3,b4=b
        t=[(b3*E4w)*P3,(b2*E4w)*P2,(b4*E3w)*P4,(b2*E3w)*P2]
        return t[0]-t[1]-t[2]+t[3]
    return N(e0),N(e1),D
def rgen(rnd): return [rnd.uniform(0.05,0.3) for _ in range(4)]
C=gen(300,21,eqr=False,rgen=rgen)
for en,ef in E0.items():
  for fn,f in (('N0/D+(N1/D)*r',lambda N0,N1,D,r: N0/D+(N1/D)*r),('N0/D+N1*r/D',lambda N0,N1,D,r: N0/D+N1*r/D),('N0/D+N1*(r/D)',lambda N0,N1,D,r: N0/D+N1*(r/D))):
    m=[0,0,0,0]
    for ps,rs,o in C:
        r=o[2]
        e=[f(*parts(ps,rs,k,ef),r)==o[1][k] for k in range(3)]
        for k in range(3): m[k]+=e[k]
        m[3]+=all(e)
    print(en,fn,m)
