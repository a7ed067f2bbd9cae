"""vector A misses of final9: single-intermediate ulp moves that repair them"""
import collections, math
L=[l.split() for l in open('/work/main/reference_data/esys/findings/fillin/fillinwp2d_vectors.txt') if not l.startswith('#')]
def dot(a,b): return a[0]*b[0]+a[1]*b[1]
def n2(p): return p[0]*p[0]+p[1]*p[1]
def sh(v,k):
    for _ in range(abs(k)): v=math.nextafter(v, math.inf if k>0 else -math.inf)
    return v
NAMES=['c','O0','O1','P1x','P1y','P2x','P2y','n1','n2','e0','Ax','Ay','Y0','Y1','VV','P1V1','qa','qb','qc','d','s','z']
def model(p1,p2,Q,D,r1,r2,pert=(None,0)):
    def P(nm,v): return sh(v,pert[1]) if pert[0]==nm else v
    n=[-D[1],D[0]]
    q1=[p1[0]-Q[0],p1[1]-Q[1]]; q2=[p2[0]-Q[0],p2[1]-Q[1]]
    t1=dot(q1,D); t2=dot(q2,D)
    c=P('c',2*(abs(t1)+abs(t2)))
    O=[P('O0',Q[0]-c*D[0]),P('O1',Q[1]-c*D[1])]
    if dot(n,q1)<0: n=[-n[0],-n[1]]
    if dot(n,q2)<0: return None
    P1=[P('P1x',p1[0]-O[0]),P('P1y',p1[1]-O[1])]; P2=[P('P2x',p2[0]-O[0]),P('P2y',p2[1]-O[1])]
    a=[P2[0]-P1[0],P2[1]-P1[1]]
    N1=P('n1',n2(P1)); N2=P('n2',n2(P2))
    e0=P('e0',0.5*(((N2-N1)-r2*r2)+r1*r1)); e1=r1-r2
    Ax=P('Ax',a[0]-e1*n[0]); Ay=P('Ay',a[1]-e1*n[1])
    if Ay==0: return None
    V0=[0.0,P('Y0',e0/Ay)]; V1=[1.0,P('Y1',-Ax/Ay)]
    R0=dot(n,V0); R1=dot(n,V1); S=R0+r1
    qa=P('qa',dot(V1,V1)-R1*R1)
    qb=P('qb',2*(((P('VV',dot(V0,V1))-P1[0]*V1[0])-P('P1V1',P1[1]*V1[1]))-S*R1))
    qc=P('qc',(dot(V0,V0)+(N1-2*dot(P1,V0)))-S*S)
    if qa==0: zs=[-qc/qb]
    else:
        d=P('d',qb*qb-4*qa*qc)
        if not d>=0: return None
        s=P('s',math.sqrt(d)); zs=[(-qb-s)/(2*qa),(-qb+s)/(2*qa)]
    best=None
    for z in zs:
        rr=R0+R1*z
        if rr>0 and (best is None or rr<best[1]): best=(z,rr)
    if best is None: return None
    z=P('z',best[0]); ML=[V0[0]+V1[0]*z,V0[1]+V1[1]*z]
    return [O[0]+ML[0],O[1]+ML[1]], dot(n,ML)
st=collections.Counter(); fx=collections.Counter(); shown=0
for t in L:
    v=[float.fromhex(x) for x in t[1:]]
    if not int(v[14]) or t[0]!='A': continue
    p1,p2,Q,D,r1,r2,c,r=(v[0:2],v[3:5],v[6:8],v[9:11],v[12],v[13],v[15:17],v[18])
    eq=lambda o: o is not None and o[1]==r and o[0][0]==c[0] and o[0][1]==c[1]
    if eq(model(p1,p2,Q,D,r1,r2)): continue
    st['miss']+=1; fixed=[]
    for nm in NAMES:
        for k in (-3,-2,-1,1,2,3):
            if eq(model(p1,p2,Q,D,r1,r2,(nm,k))): fixed.append((nm,k))
    st['fixable']+=bool(fixed)
    for f in set(x[0] for x in fixed): fx[f]+=1
    if shown<12: print('D',D,'Q',Q,fixed[:10]); shown+=1
print(st); print(fx.most_common())
