"""vector A misses of final9: variants of how the shifted coordinates are formed"""
import collections, math
import final9
L=[l.split() for l in open('/work/main/reference_data/esys/findings/fillin/fillinwp2d_vectors.txt') if not l.startswith('#')]
def dot(a,b): return a[0]*b[0]+a[1]*b[1]
def n2(p): return p[0]*p[0]+p[1]*p[1]
def var(p1,p2,Q,D,r1,r2,pf):
    L_=math.sqrt(n2(D)); Dh=[D[0]/L_,D[1]/L_]; n=[-Dh[1],Dh[0]]
    q1=[p1[0]-Q[0],p1[1]-Q[1]]; q2=[p2[0]-Q[0],p2[1]-Q[1]]
    t1=dot(q1,Dh); t2=dot(q2,Dh)
    c=2*(abs(t1)+abs(t2))
    if dot(n,q1)<0: n=[-n[0],-n[1]]
    if dot(n,q2)<0: return None
    if pf==0: O=[Q[0]-c*Dh[0],Q[1]-c*Dh[1]]; P1=[p1[0]-O[0],p1[1]-O[1]]; P2=[p2[0]-O[0],p2[1]-O[1]]
    elif pf==1: P1=[q1[0]+c*Dh[0],q1[1]+c*Dh[1]]; P2=[q2[0]+c*Dh[0],q2[1]+c*Dh[1]]; O=[Q[0]-c*Dh[0],Q[1]-c*Dh[1]]
    elif pf==2:  # frame-like: along = t + c, normal = s
        P1=[q1[0]+c*Dh[0],q1[1]+c*Dh[1]]; P2=[q2[0]+c*Dh[0],q2[1]+c*Dh[1]]; O=[Q[0],Q[1]]
    a=[P2[0]-P1[0],P2[1]-P1[1]]
    e0=0.5*(((n2(P2)-n2(P1))-r2*r2)+r1*r1); e1=r1-r2
    A=[a[0]-e1*n[0],a[1]-e1*n[1]]
    if A[1]==0: return None
    V0=[0.0,e0/A[1]]; V1=[1.0,-A[0]/A[1]]
    R0=dot(n,V0); R1=dot(n,V1); S=R0+r1
    qa=dot(V1,V1)-R1*R1
    qb=2*(((dot(V0,V1)-P1[0]*V1[0])-P1[1]*V1[1])-S*R1)
    qc=(dot(V0,V0)+(n2(P1)-2*dot(P1,V0)))-S*S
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
    if pf==2: M=[(Q[0]-c*Dh[0])+ML[0],(Q[1]-c*Dh[1])+ML[1]]; M2=[Q[0]+(ML[0]-c*Dh[0]),Q[1]+(ML[1]-c*Dh[1])]
    else: M=[O[0]+ML[0],O[1]+ML[1]]; M2=[Q[0]+(ML[0]-c*Dh[0]),Q[1]+(ML[1]-c*Dh[1])]
    return M, dot(n,ML), M2
st=collections.Counter(); shown=0
for t in L:
    v=[float.fromhex(x) for x in t[1:]]
    if not int(v[14]): continue
    kind,p1,p2,Q,D,r1,r2,c,r=(t[0],v[0:2],v[3:5],v[6:8],v[9:11],v[12],v[13],v[15:17],v[18])
    for pf in (0,1,2):
        o=var(p1,p2,Q,D,r1,r2,pf)
        if o is None: continue
        st['%s pf%d r'%(kind,pf)]+= o[1]==r
        st['%s pf%d all'%(kind,pf)]+= o[1]==r and o[0][0]==c[0] and o[0][1]==c[1]
        st['%s pf%d all(M2)'%(kind,pf)]+= o[1]==r and o[2][0]==c[0] and o[2][1]==c[1]
for k in sorted(st): print(k, st[k])
