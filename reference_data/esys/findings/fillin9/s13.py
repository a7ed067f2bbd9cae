"""Y line: FillIn-style (undivided numerators, /det and /DD per term) quadratic in x. Score x bits."""
import pickle, collections, math, itertools
D = pickle.load(open('/tmp/f9/yex.pkl','rb'))
def cand(P1,P2,r1,r2,qaf,qbf,qcf,disc=2):
    a=(P2[0]-P1[0],P2[1]-P1[1]); n1=P1[0]*P1[0]+P1[1]*P1[1]; n2=P2[0]*P2[0]+P2[1]*P2[1]
    e0=0.5*(((n2-n1)-r2*r2)+r1*r1); e1=r1-r2
    Ax=a[0]-e1; det=a[1]; DD=det*det
    N0=(0.0,e0); N1=(det,-Ax)
    P,rq,nq=(P2,r2,n2) if disc==2 else (P1,r1,n1)
    dot=lambda u,v:u[0]*v[0]+u[1]*v[1]
    if qaf==0: qa=(N1[0]*N1[0]/DD + N1[1]*N1[1]/DD) - 1.0
    elif qaf==1: qa=dot(N1,N1)/DD - 1.0
    elif qaf==2: qa=N1[1]*N1[1]/DD
    elif qaf==3: qa=(1.0 + N1[1]*N1[1]/DD) - 1.0
    elif qaf==4: qa=(N1[0]*N1[0] + N1[1]*N1[1] - det*det)/DD
    if qbf==0: qb=2.0*dot(N0,N1)/DD - 2.0*dot(P,N1)/det - 2.0*rq
    elif qbf==1: qb=2.0*(dot(N0,N1)/DD) - 2.0*(dot(P,N1)/det) - 2.0*rq
    elif qbf==2: qb=(2.0*dot(N0,N1) - 2.0*dot(P,N1)*det)/DD - 2.0*rq
    elif qbf==3: qb=2.0*(dot(N0,N1) - dot(P,N1)*det)/DD - 2.0*rq
    elif qbf==4: qb=2.0*dot((N0[0]-P[0]*det,N0[1]-P[1]*det),N1)/DD - 2.0*rq
    if qcf==0: qc=dot(N0,N0)/DD + (nq - 2.0*dot(P,N0)/det) - rq*rq
    elif qcf==1: qc=(dot(N0,N0)/DD + (nq - 2.0*dot(P,N0)/det)) - rq*rq
    elif qcf==2: qc=(N0[1]/det)*(N0[1]/det) + (nq - 2.0*P[1]*(N0[1]/det)) - rq*rq
    d=qb*qb-4.0*qa*qc
    if not d>=0: return None
    s=math.sqrt(d); xs=[(-qb-s)/(2.0*qa),(-qb+s)/(2.0*qa)] if qa!=0 else [-qc/qb]
    xs=[x for x in xs if x>0]
    return min(xs) if xs else None
st=collections.Counter()
for (cl,yc), L in D.items():
    if yc=='pq': continue
    for c, res in L[:1500]:
        u1, v1, u2, v2, r1, r2, X, R, o = c
        for f in itertools.product(range(5),range(5),range(3),(1,2)):
            x=cand((v1,u1),(v2,u2),r1,r2,*f)
            for sg in (1.0,-1.0):
                ol=res['Y',sg]
                if not ol[0]: continue
                st[(yc,f,sg)]+= x==ol[1][0]
tot=collections.Counter()
for (yc,f,sg),v in st.items(): tot[f]+=v
for f,v in tot.most_common(10): print(f, v, [(yc,sg,st[(yc,f,sg)]) for yc in ('p','n') for sg in (1.0,-1.0)])
