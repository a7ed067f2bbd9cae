"""vector file: how a = P2 - P1 (and e0) are formed: shifted, relative to Q, or raw p2 - p1"""
import collections, math
L=[l.split() for l in open('/work/main/reference_data/esys/findings/fillin/fillinwp2d_vectors.txt') if not l.startswith('#')]
def dot(a,b): return a[0]*b[0]+a[1]*b[1]
def n2(p): return p[0]*p[0]+p[1]*p[1]
def model(p1,p2,Q,D,r1,r2,af,ef):
    Lh=math.sqrt(n2(D)); Dh=[D[0]/Lh,D[1]/Lh]; n=[-Dh[1],Dh[0]]
    q1=[p1[0]-Q[0],p1[1]-Q[1]]; q2=[p2[0]-Q[0],p2[1]-Q[1]]
    t1=dot(q1,Dh); t2=dot(q2,Dh); c=2*(abs(t1)+abs(t2))
    O=[Q[0]-c*Dh[0],Q[1]-c*Dh[1]]
    if dot(n,q1)<0: n=[-n[0],-n[1]]
    if dot(n,q2)<0: return None
    P1=[p1[0]-O[0],p1[1]-O[1]]; P2=[p2[0]-O[0],p2[1]-O[1]]
    a={0:[P2[0]-P1[0],P2[1]-P1[1]],1:[q2[0]-q1[0],q2[1]-q1[1]],2:[p2[0]-p1[0],p2[1]-p1[1]]}[af]
    if ef==0: e0=0.5*(((n2(P2)-n2(P1))-r2*r2)+r1*r1)
    else:   # e0 from the Q frame, moved to O: e0_O = e0_Q + a.(Q-O)
        e0q=0.5*(((n2(q2)-n2(q1))-r2*r2)+r1*r1); e0=e0q+dot(a,[Q[0]-O[0],Q[1]-O[1]])
    e1=r1-r2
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
    return [O[0]+ML[0],O[1]+ML[1]], dot(n,ML)
st=collections.Counter()
for t in L:
    v=[float.fromhex(x) for x in t[1:]]
    if not int(v[14]): continue
    kind,p1,p2,Q,D,r1,r2,c,r=(t[0],v[0:2],v[3:5],v[6:8],v[9:11],v[12],v[13],v[15:17],v[18])
    for af in (0,1,2):
        for ef in (0,1):
            o=model(p1,p2,Q,D,r1,r2,af,ef)
            st['%s a%d e%d'%(kind,af,ef)]+= o is not None and o[1]==r and o[0][0]==c[0] and o[0][1]==c[1]
for k in sorted(st): print(k, st[k])
