"""shifted model: qb = 2*(sum of T1=V0.y*V1.y, -P.x*V1.x, -P.y*V1.y, -S*R1) in every summation tree"""
import math, collections, itertools
exec(open('s64.py').read().split('res=[]')[0])
def dot(a,b): return a[0]*b[0]+a[1]*b[1]
def n2(p): return p[0]*p[0]+p[1]*p[1]
def trees(items):
    if len(items)==1: yield items[0]; return
    for i in range(1,len(items)):
        for l in trees(items[:i]):
            for r in trees(items[i:]): yield ('+',l,r)
def ev(t,vals):
    if isinstance(t,str): return vals[t]
    return ev(t[1],vals)+ev(t[2],vals)
TREES=[]
for perm in itertools.permutations(['a','b','c','d']):
    for t in trees(list(perm)): TREES.append(t)
def model(p1,p2,Q,D,r1,r2,tree):
    n=[-D[1],D[0]]
    t1=(p1[0]-Q[0])*D[0]+(p1[1]-Q[1])*D[1]; t2=(p2[0]-Q[0])*D[0]+(p2[1]-Q[1])*D[1]
    c=2*(abs(t1)+abs(t2)); O=[Q[0]-c*D[0],Q[1]-c*D[1]]
    if dot(n,[p1[0]-Q[0],p1[1]-Q[1]])<0: n=[-n[0],-n[1]]
    P1=[p1[0]-O[0],p1[1]-O[1]]; P2=[p2[0]-O[0],p2[1]-O[1]]
    a=[P2[0]-P1[0],P2[1]-P1[1]]
    e0=0.5*(((n2(P2)-n2(P1))-r2*r2)+r1*r1); e1=r1-r2
    Ax=a[0]-e1*n[0]; Ay=a[1]-e1*n[1]
    V0=[0.0,e0/Ay]; V1=[1.0,-Ax/Ay]
    R0=dot(n,V0); R1=dot(n,V1); S=R0+r1
    vals={'a':V0[1]*V1[1],'b':-(P1[0]*V1[0]),'c':-(P1[1]*V1[1]),'d':-(S*R1)}
    qa=dot(V1,V1)-R1*R1
    qb=2*ev(tree,vals)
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
data=[x for x in vec+ex if x[0]!='G']
res=[]
seen=set()
for tr in TREES:
    key=str(tr)
    st=collections.Counter()
    for kind,p1,p2,Q,Dv,r1,r2,c,r in data:
        o=model(p1,p2,Q,Dv,r1,r2,tr)
        st[kind]+= o is not None and o[1]==r and o[0][0]==c[0] and o[0][1]==c[1]
    res.append((sum(st.values()),key,dict(st)))
res.sort(reverse=True)
for r_ in res[:8]: print(r_)
print('n', collections.Counter(x[0] for x in data))
