import pickle, math, itertools
sq=math.sqrt
cs=pickle.load(open('cbig.pkl','rb'))
def cand(p1,p2,r1,r2,V):
    nv,refv,qav,qbv,qcv,rv=V
    u1,v1,u2,v2=p1[0],p1[1],p2[0],p2[1]
    n1=u1*u1+v1*v1; n2=u2*u2+v2*v2
    if nv==0:
        N0=0.5*((n2-(r2*r2-r1*r1))-n1); D=(v2-v1)-(r1-r2); N1=-(u2-u1)
    elif nv==1:
        N0=(n2-r2*r2)-(n1-r1*r1); D=2*((v2+r2)-(v1+r1)); N1=-2*(u2-u1)
    elif nv==2:
        N0=0.5*((n2-(r2*r2-r1*r1))-n1); D=(v2-v1)+(r2-r1); N1=u1-u2
    DD=D*D
    u,v,rr=(u1,v1,r1) if refv==0 else (u2,v2,r2)
    nn=u*u+v*v
    if qav==0: A=D*D/DD+N1*N1/DD-N1*N1/DD
    elif qav==1: A=1.0+N1*N1/DD-N1*N1/DD
    elif qav==2: A=1.0
    elif qav==3: A=(D*D+N1*N1)/DD-N1*N1/DD
    if qbv==0: B=2.0*(N0*N1)/DD-2.0*(u*D+v*N1)/D-(2.0*N0*N1/DD+2.0*rr*N1/D)
    elif qbv==1: B=2.0*(N0*N1)/DD-2.0*(u*D+v*N1)/D-2.0*N0*N1/DD-2.0*rr*N1/D
    elif qbv==2: B=2.0*(N0*N1)/DD-2.0*(u*D+v*N1)/D-2.0*(N0/D+rr)*N1/D
    elif qbv==3: B=2.0*(N0*N1)/DD-2.0*(u*D+v*N1)/D-2.0*(N0/D+rr)*(N1/D)
    elif qbv==4: B=-2.0*(u*D+v*N1)/D-2.0*rr*N1/D
    if qcv==0: C=N0*N0/DD+(nn-2.0*(v*N0)/D)-(N0/D+rr)*(N0/D+rr)
    elif qcv==1: C=N0*N0/DD+(nn-2.0*(v*N0)/D)-N0*N0/DD-2.0*rr*N0/D-rr*rr
    elif qcv==2: C=N0*N0/DD+(nn-2.0*(v*N0)/D)-(N0*N0/DD+2.0*rr*N0/D+rr*rr)
    elif qcv==3: C=N0*N0/DD+(nn-2.0*(v*N0)/D)-rr*rr-(N0*N0/DD+2.0*rr*N0/D)
    elif qcv==4: C=N0*N0/DD+(nn-2.0*(v*N0)/D)-(N0*N0/DD+2.0*(rr*N0)/D)-rr*rr
    elif qcv==5: C=(nn-2.0*(v*N0)/D)-2.0*rr*N0/D-rr*rr
    Dq=B*B-4.0*A*C
    if not Dq>=0: return None
    s=sq(Dq); out=[]
    for x in ((-B-s)/(2.0*A),(-B+s)/(2.0*A)):
        if rv==0: r=N0/D+N1*x/D
        elif rv==1: r=(N0+N1*x)/D
        elif rv==2: r=N0/D+(N1/D)*x
        if r>0: out.append((r,x))
    return min(out) if out else None
res=[]
for V in itertools.product(range(3),range(2),range(4),range(5),range(6),range(3)):
    m={0.0:0,1024.0:0,4096.0:0}; mx=0
    for p1,p2,r1,r2,R,gx,T in cs:
        try: c=cand(p1,p2,r1,r2,V)
        except ZeroDivisionError: c=None
        if c is None: continue
        m[T]+=c[0]==R; mx+=(c[1]-T==gx)
    res.append((sum(m.values()),m,mx,V))
res.sort(key=lambda t:-t[0])
for r in res[:10]: print(r)
