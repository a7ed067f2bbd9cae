"""shifted model (bf=2): misses on the exact-answer X/Y sets and vector A; which single intermediate, moved by k ulp, repairs them"""
import math, collections, pickle
exec(open('s64.py').read().split('res=[]')[0])
def dot(a,b): return a[0]*b[0]+a[1]*b[1]
def n2(p): return p[0]*p[0]+p[1]*p[1]
def sh(v,k):
    for _ in range(abs(k)): v=math.nextafter(v, math.inf if k>0 else -math.inf)
    return v
NAMES=['e0','Ax','Ay','Y0','Y1','VP0','VP1','qa','qb','qc','d','s']
def model(p1,p2,Q,D,r1,r2,pert=None):
    k=pert or (None,0)
    def P(nm,v): return sh(v,k[1]) if k[0]==nm else v
    n=[-D[1],D[0]]
    t1=(p1[0]-Q[0])*D[0]+(p1[1]-Q[1])*D[1]; t2=(p2[0]-Q[0])*D[0]+(p2[1]-Q[1])*D[1]
    c=2*(abs(t1)+abs(t2)); O=[Q[0]-c*D[0],Q[1]-c*D[1]]
    if dot(n,[p1[0]-Q[0],p1[1]-Q[1]])<0: n=[-n[0],-n[1]]
    P1=[p1[0]-O[0],p1[1]-O[1]]; P2=[p2[0]-O[0],p2[1]-O[1]]
    a=[P2[0]-P1[0],P2[1]-P1[1]]
    e0=P('e0',0.5*(((n2(P2)-n2(P1))-r2*r2)+r1*r1)); e1=r1-r2
    Ax=P('Ax',a[0]-e1*n[0]); Ay=P('Ay',a[1]-e1*n[1])
    V0=[0.0,P('Y0',e0/Ay)]; V1=[1.0,P('Y1',-Ax/Ay)]
    R0=dot(n,V0); R1=dot(n,V1); S=R0+r1
    qa=P('qa',dot(V1,V1)-R1*R1)
    qb=P('qb',2*(P('VP0',dot(V0,V1))-P('VP1',dot(P1,V1)))-2*S*R1)
    qc=P('qc',(dot(V0,V0)+(n2(P1)-2*dot(P1,V0)))-S*S)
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
    z=best[0]; ML=[V0[0]+V1[0]*z,V0[1]+V1[1]*z]
    return [O[0]+ML[0],O[1]+ML[1]], dot(n,ML)
st=collections.Counter(); ex_=collections.defaultdict(collections.Counter)
for kind,p1,p2,Q,Dv,r1,r2,c,r in vec+ex:
    if kind=='G': continue
    eq=lambda o: o is not None and o[1]==r and o[0][0]==c[0] and o[0][1]==c[1]
    st[kind+' n']+=1
    if eq(model(p1,p2,Q,Dv,r1,r2)): st[kind+' ok']+=1; continue
    fixed=set()
    for nm in NAMES:
        for k in (-4,-3,-2,-1,1,2,3,4):
            if eq(model(p1,p2,Q,Dv,r1,r2,(nm,k))): fixed.add(nm); ex_[kind][(nm,k)]+=1
    st[kind+' miss']+=1; st[kind+' fixable']+=bool(fixed)
    for nm in fixed: st[kind+' fix by '+nm]+=1
for k in sorted(st): print(k, st[k])
for kind in ex_: print(kind, ex_[kind].most_common(12))
