"""vector A failing cases: origin O = Q - c0*Dhat + b*n (line through Q kept exact via h): feasible b?"""
import collections, math
L=[l.split() for l in open('/work/main/reference_data/esys/findings/fillin/fillinwp2d_vectors.txt') if not l.startswith('#')]
def dot(a,b): return a[0]*b[0]+a[1]*b[1]
def n2(p): return p[0]*p[0]+p[1]*p[1]
def run(p1,p2,Q,D,r1,r2,O):
    n=[-D[1],D[0]]
    if dot(n,[p1[0]-Q[0],p1[1]-Q[1]])<0: n=[-n[0],-n[1]]
    P1=[p1[0]-O[0],p1[1]-O[1]]; P2=[p2[0]-O[0],p2[1]-O[1]]
    h=dot(n,[Q[0]-O[0],Q[1]-O[1]])
    a=[P2[0]-P1[0],P2[1]-P1[1]]; e0=0.5*(((n2(P2)-n2(P1))-r2*r2)+r1*r1); e1=r1-r2
    e0=e0-e1*h
    A=[a[0]-e1*n[0],a[1]-e1*n[1]]
    V0=[0.0,e0/A[1]]; V1=[1.0,-A[0]/A[1]]
    R0=dot(n,V0)-h; R1=dot(n,V1); S=R0+r1; W=[V0[0]-P1[0],V0[1]-P1[1]]
    qa=dot(V1,V1)-R1*R1; qb=2*dot(W,V1)-2*S*R1; qc=(dot(V0,V0)+(n2(P1)-2*dot(P1,V0)))-S*S
    if qa==0: zs=[-qc/qb]
    else:
        d=qb*qb-4*qa*qc
        if not d>=0: return None
        s=math.sqrt(d); zs=[(-qb-s)/(2*qa),(-qb+s)/(2*qa)]
    best=None
    for z in zs:
        rr=R0+R1*z
        if rr>0 and (best is None or rr<best[1]): best=(z,rr)
    if best is None: return None
    z=best[0]; ML=[V0[0]+V1[0]*z,V0[1]+V1[1]*z]
    return [O[0]+ML[0],O[1]+ML[1]], dot(n,ML)-h
n_=0; st=collections.Counter()
for t in L:
    v=[float.fromhex(x) for x in t[1:]]
    if not int(v[14]) or t[0]!='A': continue
    p1,p2,Q,D,r1,r2,c,r=(v[0:2],v[3:5],v[6:8],v[9:11],v[12],v[13],v[15:17],v[18])
    t1=(p1[0]-Q[0])*D[0]+(p1[1]-Q[1])*D[1]; t2=(p2[0]-Q[0])*D[0]+(p2[1]-Q[1])*D[1]
    c0=2*(abs(t1)+abs(t2))
    nn=[-D[1],D[0]]
    def ok(b):
        O=[Q[0]-c0*D[0]+b*nn[0],Q[1]-c0*D[1]+b*nn[1]]
        o=run(p1,p2,Q,D,r1,r2,O)
        return o is not None and o[1]==r and o[0][0]==c[0] and o[0][1]==c[1]
    st['n']+=1
    if ok(0.0): st['b=0 ok']+=1; continue
    s1=dot(nn,[p1[0]-Q[0],p1[1]-Q[1]]); s2=dot(nn,[p2[0]-Q[0],p2[1]-Q[1]])
    fe=[k/16 for k in range(-160,161) if ok(k/16)]
    st['fail, some b']+=bool(fe)
    if n_<12: print('t1 %+.2f t2 %+.2f s1 %+.2f s2 %+.2f c0 %.2f feasible b:'%(t1,t2,s1,s2,c0), fe[:12]); n_+=1
print(st)
