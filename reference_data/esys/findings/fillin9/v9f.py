"""vector file A: which parts need the shifted origin? row (e0, A) vs quadratic (W, n2(P), qc) vs output"""
import collections, math, itertools
L=[l.split() for l in open('/work/main/reference_data/esys/findings/fillin/fillinwp2d_vectors.txt') if not l.startswith('#')]
def dot(a,b): return a[0]*b[0]+a[1]*b[1]
def n2(p): return p[0]*p[0]+p[1]*p[1]
def run(p1,p2,Q,D,r1,r2,Orow,Oq,Oout):
    n=[-D[1],D[0]]
    if dot(n,[p1[0]-Q[0],p1[1]-Q[1]])<0: n=[-n[0],-n[1]]
    # row relative to Orow: A.(M - Orow) = e0
    P1=[p1[0]-Orow[0],p1[1]-Orow[1]]; P2=[p2[0]-Orow[0],p2[1]-Orow[1]]
    a=[P2[0]-P1[0],P2[1]-P1[1]]; e0=0.5*(((n2(P2)-n2(P1))-r2*r2)+r1*r1); e1=r1-r2
    A=[a[0]-e1*n[0],a[1]-e1*n[1]]
    Y0=e0/A[1]; Y1=-A[0]/A[1]
    # re-express the row line relative to Oq: point at x (rel Oq) = x + Oq.x - Orow.x
    dx=Oq[0]-Orow[0]; dy=Oq[1]-Orow[1]
    Y0q=(Y0+Y1*dx)-dy if (dx or dy) else Y0
    V0=[0.0,Y0q]; V1=[1.0,Y1]
    P=[p1[0]-Oq[0],p1[1]-Oq[1]]
    R0=dot(n,V0); R1=dot(n,V1); S=R0+r1; W=[V0[0]-P[0],V0[1]-P[1]]
    qa=dot(V1,V1)-R1*R1; qb=2*dot(W,V1)-2*S*R1; qc=(dot(V0,V0)+(n2(P)-2*dot(P,V0)))-S*S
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
    M=[Oq[0]+ML[0],Oq[1]+ML[1]]
    return M, dot(n,ML)
st=collections.Counter()
for t in L:
    v=[float.fromhex(x) for x in t[1:]]
    if not int(v[14]) or t[0]!='A': continue
    p1,p2,Q,D,r1,r2,c,r=(v[0:2],v[3:5],v[6:8],v[9:11],v[12],v[13],v[15:17],v[18])
    t1=(p1[0]-Q[0])*D[0]+(p1[1]-Q[1])*D[1]; t2=(p2[0]-Q[0])*D[0]+(p2[1]-Q[1])*D[1]
    cc=2*(abs(t1)+abs(t2)); O=[Q[0]-cc*D[0],Q[1]-cc*D[1]]
    for lab,(Orow,Oq) in (('QQ',(Q,Q)),('OO',(O,O)),('rowO qQ',(O,Q)),('rowQ qO',(Q,O))):
        o=run(p1,p2,Q,D,r1,r2,Orow,Oq,None)
        st[lab]+= o is not None and o[1]==r and o[0][0]==c[0] and o[0][1]==c[1]
print(st)
