# 12-bit and generic: variants of the rhs scaling inside the expanded numerator
import itertools
from common import *
def lin(ps,k,v):
    p1=ps[0]
    a2,a3,a4=[[pj[i]-p1[i] for i in range(3)]+[0.5*(n2(pj)-n2(p1))] for pj in ps[1:]]
    u=(k+1)%3; w=(k+2)%3
    c2,c3,c4=a2[u],a3[u],a4[u]
    P2=c3*c4;P3=c2*c4;P4=c2*c3
    R2=[x*P2 for x in a2]; R3=[x*P3 for x in a3]; R4=[x*P4 for x in a4]
    E3w=R3[w]-R2[w]; E4w=R4[w]-R2[w]; E3k=R3[k]-R2[k]; E4k=R4[k]-R2[k]
    D=E3k*E4w-E4k*E3w
    b2,b3,b4=a2[3],a3[3],a4[3]
    if v==0: t=[(b3*P3)*E4w,(b2*P2)*E4w,(b4*P4)*E3w,(b2*P2)*E3w]
    if v==1: t=[((b3*c2)*c4)*E4w,((b2*c3)*c4)*E4w,((b4*c2)*c3)*E3w,((b2*c3)*c4)*E3w]
    if v==2: t=[((b3*c4)*c2)*E4w,((b2*c4)*c3)*E4w,((b4*c3)*c2)*E3w,((b2*c4)*c3)*E3w]
    if v==3: t=[b3*(P3*E4w),b2*(P2*E4w),b4*(P4*E3w),b2*(P2*E3w)]
    if v==4: t=[(b3*E4w)*P3,(b2*E4w)*P2,(b4*E3w)*P4,(b2*E3w)*P2]
    if v==5: t=[b3*(c2*(c4*E4w)),b2*(c3*(c4*E4w)),b4*(c2*(c3*E3w)),b2*(c3*(c4*E3w))]
    if v==6: t=[(b3*E4w)*P3,(b2*P2)*E4w,(b4*E3w)*P4,(b2*P2)*E3w]
    N=t[0]-t[1]-t[2]+t[3]
    return N/D
if __name__=="__main__":
 for bits in (12,None):
     C=gen(200,100+(bits or 0),bits=bits)
     for v in range(7):
         m=[0,0,0,0]
         for ps,rs,o in C:
             e=[lin(ps,k,v)==o[1][k] for k in range(3)]
             for k in range(3): m[k]+=e[k]
             m[3]+=all(e)
         print(bits,v,m)
