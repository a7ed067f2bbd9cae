import pickle, math, itertools
sq=math.sqrt
G=pickle.load(open('cgar.pkl','rb'))
def cand(p1,p2,r1,r2,V):
    nv,dv,qav,qbv,qcv,rv=V
    u1,v1,u2,v2=p1[0],p1[1],p2[0],p2[1]
    n1=u1*u1+v1*v1; n2=u2*u2+v2*v2
    if nv==0: N0=0.5*((n2-(r2*r2-r1*r1))-n1); D=(v2-v1)-(r1-r2); N1=-(u2-u1)
    elif nv==1: N0=(n2-r2*r2)-(n1-r1*r1); D=2*((v2+r2)-(v1+r1)); N1=-2*(u2-u1)
    elif nv==2: N0=0.5*((n2-(r2*r2-r1*r1))-n1); D=(v2-v1)+(r2-r1); N1=u1-u2
    elif nv==3: N0=0.5*((n2-n1)-(r2*r2-r1*r1)); D=(v2-v1)-(r1-r2); N1=-(u2-u1)
    u,v,rr=u1,v1,r1
    nn=n1
    if dv==0: al=N0/D; be=N1/D
    else: al=N0/D; be=-(u2-u1)/D if nv!=1 else -2*(u2-u1)/D
    if qav==0: A=1.0+be*be-be*be
    elif qav==1: A=(1.0+be*be)-be*be
    elif qav==2: A=1.0+N1*N1/(D*D)-N1*N1/(D*D)
    B={0:lambda:2.0*(be*(al-v)-u)-2.0*be*(al+rr),
       1:lambda:-2.0*u+2.0*be*(al-v)-2.0*be*(al+rr),
       2:lambda:2.0*al*be-2.0*(u+v*be)-2.0*be*(al+rr),
       3:lambda:2.0*al*be-2.0*(u+v*be)-2.0*(al+rr)*be,
       4:lambda:2.0*al*be-2.0*u-2.0*v*be-2.0*be*al-2.0*be*rr,
       5:lambda:2.0*al*be-2.0*(u+v*be)-(2.0*al*be+2.0*rr*be),
       6:lambda:2.0*(al*be)-2.0*(u*1.0+v*be)-2.0*be*(al+rr),
       7:lambda:2.0*be*(al-v)-2.0*u-2.0*be*(al+rr)}[qbv]()
    C={0:lambda:u*u+(al-v)*(al-v)-(al+rr)*(al+rr),
       1:lambda:al*al+(nn-2.0*v*al)-(al+rr)*(al+rr),
       2:lambda:al*al+(nn-2.0*v*al)-al*al-2.0*rr*al-rr*rr,
       3:lambda:al*al+(nn-2.0*v*al)-(al*al+2.0*rr*al)-rr*rr,
       4:lambda:al*al+(nn-2.0*v*al)-(al*al+2.0*rr*al+rr*rr),
       5:lambda:al*al-2.0*v*al+nn-(al+rr)*(al+rr),
       6:lambda:(al-v)*(al-v)+u*u-(al+rr)*(al+rr),
       7:lambda:al*al+nn-2.0*v*al-(al+rr)*(al+rr)}[qcv]()
    Dq=B*B-4.0*A*C
    if not Dq>=0 or A==0: return None
    s=sq(Dq); out=[]
    for x in ((-B-s)/(2.0*A),(-B+s)/(2.0*A)):
        r=al+be*x if rv==0 else N0/D+N1*x/D
        if r>0: out.append((r,x))
    return min(out) if out else None
res=[]
for V in itertools.product(range(4),range(2),range(3),range(8),range(8),range(2)):
    m=0;f=0
    for p1,p2,r1,r2,a in G:
        try: c=cand(p1,p2,r1,r2,V)
        except (ZeroDivisionError,OverflowError): c=None
        if c is None: f+=(not a[0]); continue
        m+= a[0] and c[0]==a[2]
    res.append((m+f,m,f,V))
res.sort(reverse=True); print(res[:10])
