import pickle, math, itertools, sys, decimal
sq=math.sqrt
exec(open('s1.py').read().split('def cand')[0])
def cand(p1,p2,r1,r2,V):
    nv,refv,qav,qbv,qcv=V
    u1,v1,u2,v2=p1[0],p1[1],p2[0],p2[1]
    n1=u1*u1+v1*v1; n2=u2*u2+v2*v2
    k1=v1+r1;k2=v2+r2
    if nv==0:
        N0=0.5*((n2-(r2*r2-r1*r1))-n1); D=(v2-v1)-(r1-r2); N1=-(u2-u1)
    elif nv==1:
        N0=(n2-r2*r2)-(n1-r1*r1); D=2*(k2-k1); N1=-2*(u2-u1)
    DD=D*D
    u,v,rr=(u1,v1,r1) if refv==0 else (u2,v2,r2)
    nn=u*u+v*v
    if qav==0: A=1.0+N1*N1/DD-N1*N1/DD
    elif qav==1: A=1.0
    elif qav==2: A=(1.0+N1*N1/DD)-N1*N1/DD
    if qbv==0: B=2.0*N0*N1/DD-2.0*(u+v*N1/D)-2.0*N0*N1/DD-2.0*rr*N1/D
    elif qbv==1: B=2.0*N0*N1/DD-2.0*(u*D+v*N1)/D-2.0*(N0*N1/DD+rr*N1/D)
    elif qbv==2: B=2.0*N0*N1/DD-2.0*(u*D+v*N1)/D-2.0*N0*N1/DD-2.0*rr*N1/D
    elif qbv==3: B=-2.0*u-2.0*(v+rr)*N1/D
    elif qbv==4: B=2.0*(N0*N1/DD)-2.0*u-2.0*v*(N1/D)-2.0*(N0/D+rr)*(N1/D)
    if qcv==0: C=N0*N0/DD+(nn-2.0*v*N0/D)-(N0/D+rr)*(N0/D+rr)
    elif qcv==1: C=N0*N0/DD+(nn-2.0*v*N0/D)-N0*N0/DD-2.0*rr*N0/D-rr*rr
    elif qcv==2: C=N0*N0/DD+(nn-2.0*v*N0/D)-(N0*N0/DD+2.0*rr*N0/D)-rr*rr
    elif qcv==3: C=N0*N0/DD+(nn-2.0*(v*N0)/D)-rr*rr-(N0*N0/DD+2.0*rr*N0/D)
    elif qcv==4: C=(N0*N0/DD+(nn-2.0*v*N0/D))-(N0/D+rr)**2
    elif qcv==5: al=N0/D; C=al*al+(nn-2.0*v*al)-(al+rr)*(al+rr)
    Dq=B*B-4.0*A*C
    if not Dq>=0: return None
    s=sq(Dq); out=[]
    for x in ((-B-s)/(2.0*A),(-B+s)/(2.0*A)):
        for rvv in (0,):
            r=N0/D+N1*x/D
        if r>0: out.append((r,x))
    return min(out) if out else None
res=[]
for V in itertools.product(range(2),range(2),range(3),range(5),range(6)):
    sc={}
    for name,cs in sets.items():
        m=0;mx=0
        for p1,p2,r1,r2,R,gx,T in cs:
            try: c=cand(p1,p2,r1,r2,V)
            except ZeroDivisionError: c=None
            if c is None: continue
            m+=c[0]==R; mx+=(c[1]-T==gx)
        sc[name]=(m,mx)
    res.append((sc['c1'][0]+sc['T'][0],V,sc))
res.sort(key=lambda t:-t[0])
for r in res[:10]: print(r)
