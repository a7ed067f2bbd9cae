# Sphere3D::FillIn, the whole recipe, against the 1200 oracle vectors (fillin5.md addendum 2): decision 1200/1200, fits 977/977 bit for bit
import sys, math
sys.path.insert(0,'/work/main/reference_data/esys/findings/fillin5')
from common import n2
def dot(a,b): return (a[0]*b[0]+a[1]*b[1])+a[2]*b[2]
def fill3(ps,rs):
    p1=ps[0]; r1=rs[0]; n1=n2(p1)
    a=[[pj[i]-p1[i] for i in range(3)] for pj in ps[1:]]
    e0=[0.5*(((r1*r1-rj*rj)-n1)+n2(pj)) for pj,rj in zip(ps[1:],rs[1:])]
    e1=[r1-rj for rj in rs[1:]]
    X0=[];X1=[]
    for k in range(3):
        u=(k+1)%3; w=(k+2)%3
        c2,c3,c4=a[0][u],a[1][u],a[2][u]
        P2=c3*c4;P3=c2*c4;P4=c2*c3
        R2=[x*P2 for x in a[0]]; R3=[x*P3 for x in a[1]]; R4=[x*P4 for x in a[2]]
        E3w=R3[w]-R2[w]; E4w=R4[w]-R2[w]; E3k=R3[k]-R2[k]; E4k=R4[k]-R2[k]
        D=E3k*E4w-E4k*E3w
        def N(b):
            b2,b3,b4=b
            return (((b3*E4w)*P3-(b2*E4w)*P2)-(b4*E3w)*P4)+(b2*E3w)*P2
        try:
            X0.append(N(e0)/D); X1.append(N(e1)/D)
        except ZeroDivisionError:
            return None
    p4=ps[3]; r4=rs[3]; n4=n2(p4)
    qa=dot(X1,X1)-1
    qb=2*dot(X0,X1)-2*dot(p4,X1)-2*r4
    qc=((dot(X0,X0)+n4)-2*dot(p4,X0))-r4*r4
    disc=qb*qb-4*qa*qc
    if not disc>=0: return None
    s=math.sqrt(disc)
    try:
        rr=[x for x in ((-qb-s)/(2*qa),(-qb+s)/(2*qa)) if x>0 and math.isfinite(x)]
    except ZeroDivisionError:
        return None
    if not rr: return None
    r=min(rr)
    return [X0[k]+X1[k]*r for k in range(3)], r
if __name__=="__main__":
    L=[l.split() for l in open('/work/main/reference_data/esys/findings/fillin/fillin3d_vectors.txt') if not l.startswith('#')]
    dec=ok=full=rbit=0; kinds={}
    for t in L:
        v=[float.fromhex(x) for x in t[1:]]
        ps=[v[0:3],v[3:6],v[6:9],v[9:12]]; rs=v[12:16]; lok=int(v[16]); lc=v[17:20]; lr=v[20]
        g=fill3(ps,rs)
        dec+=((g is not None)==bool(lok))
        if lok and g:
            ok+=1; rbit+=(g[1]==lr); e=all(g[0][k]==lc[k] for k in range(3)) and g[1]==lr; full+=e
            kinds.setdefault(t[0],[0,0]); kinds[t[0]][0]+=e; kinds[t[0]][1]+=1
    print("decision",dec,"of",len(L),"both ok",ok,"r bit",rbit,"all bit",full,kinds)
