# best of fam3 (D cross, N expanded) with rhs variants and N term groupings
import pickle, itertools
from common import *
CG=pickle.load(open('/tmp/f5/eq.pkl','rb'))
def nn(p,v):
    if v==0: return p[0]*p[0]+p[1]*p[1]+p[2]*p[2]
    return p[0]*p[0]+(p[1]*p[1]+p[2]*p[2])
def rows(ps,rv):
    p1=ps[0]
    def b(pj):
        if rv==0: return 0.5*(nn(pj,0)-nn(p1,0))
        if rv==1: return 0.5*nn(pj,0)-0.5*nn(p1,0)
        if rv==2: return 0.5*(nn(pj,1)-nn(p1,1))
        if rv==3: return 0.5*((pj[0]*pj[0]-p1[0]*p1[0])+(pj[1]*pj[1]-p1[1]*p1[1])+(pj[2]*pj[2]-p1[2]*p1[2]))
    return [[pj[i]-p1[i] for i in range(3)]+[b(pj)] for pj in ps[1:]]
def cand(ps,k,rv,nv):
    a2,a3,a4=rows(ps,rv); u=(k+1)%3; w=(k+2)%3
    c2,c3,c4=a2[u],a3[u],a4[u]
    P2=c3*c4;P3=c2*c4;P4=c2*c3
    R2=[x*P2 for x in a2]; R3=[x*P3 for x in a3]; R4=[x*P4 for x in a4]
    E3w=R3[w]-R2[w]; E4w=R4[w]-R2[w]; E3k=R3[k]-R2[k]; E4k=R4[k]-R2[k]
    D=E3k*E4w-E4k*E3w
    b2,b3,b4=a2[3],a3[3],a4[3]
    if nv==0: N=R3[3]*E4w-R2[3]*E4w-R4[3]*E3w+R2[3]*E3w
    if nv==1: N=b3*(P3*E4w)-b2*(P2*E4w)-b4*(P4*E3w)+b2*(P2*E3w)
    if nv==2: N=(b3*P3)*E4w-(b2*P2)*E4w-(b4*P4)*E3w+(b2*P2)*E3w
    if nv==3: N=R3[3]*E4w-R4[3]*E3w-R2[3]*E4w+R2[3]*E3w
    if nv==4: N=R3[3]*E4w-(R2[3]*E4w+R4[3]*E3w)+R2[3]*E3w
    if nv==5: N=(R3[3]*E4w-R2[3]*E4w)-R4[3]*E3w+R2[3]*E3w
    if nv==6: N=R2[3]*E3w-R2[3]*E4w+R3[3]*E4w-R4[3]*E3w
    if nv==7: N=-R2[3]*E4w+R3[3]*E4w+R2[3]*E3w-R4[3]*E3w
    if nv==8: N=R3[3]*E4w-R2[3]*E4w+(R2[3]*E3w-R4[3]*E3w)
    return N/D
res=[]
for rv,nv in itertools.product(range(4),range(9)):
    m=[0,0,0,0]
    for ps,rs,oo in CG:
        al=True
        for k in range(3):
            try: e=cand(ps,k,rv,nv)==oo[1][k]
            except ZeroDivisionError: e=False
            m[k]+=e; al&=e
        m[3]+=al
    res.append((sum(m[:3]),rv,nv,m))
res.sort(reverse=True)
for r in res[:10]: print(r)
