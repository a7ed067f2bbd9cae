import pickle, math, itertools, sys
sq=math.sqrt
c1=pickle.load(open('c1.pkl','rb'))
c256=pickle.load(open('c256.pkl','rb'))
sets={'c1':[(p1,p2,r1,r2,o[2],o[1][0],0.0) for p1,p2,r1,r2,o in c1],
      'T':[(p1,p2,r1,r2,R,gx,p1[0]-(p1[0]-64.0) if False else None) for p1,p2,r1,r2,M,R,gx in c256]}
# for T set store T
sets['T']=[(p1,p2,r1,r2,R,gx,(64.0 if i<len(c256)//2 else 256.0)) for i,(p1,p2,r1,r2,M,R,gx) in enumerate(c256)]
def cand(p1,p2,r1,r2,V):
    av,refv,bv,cv,rv,xv=V
    u1,v1,u2,v2=p1[0],p1[1],p2[0],p2[1]
    n1=u1*u1+v1*v1; n2=u2*u2+v2*v2
    k1=v1+r1;k2=v2+r2
    if av==0:   # from FillIn row: a.M = e0 + e1 r with M=(x,r)
        e0=0.5*((n2-(r2*r2-r1*r1))-n1); e1=r1-r2; kq=(v2-v1)-e1
        al=e0/kq; be=-(u2-u1)/kq
    elif av==1:
        h=(n2-r2*r2)-(n1-r1*r1); kk=k2-k1; al=h/(2*kk); be=-(u2-u1)/kk
    elif av==2:
        h=(n2-n1)-(r2*r2-r1*r1); kk=2*(v2-v1)+2*(r2-r1); al=h/kk; be=-2*(u2-u1)/kk
    elif av==3:
        e0=0.5*((n2-(r2*r2-r1*r1))-n1); e1=r1-r2; kq=(v2-v1)-e1
        al=e0/kq; be=(u1-u2)/kq
    elif av==4:
        h=(n1-n2)-(r1*r1-r2*r2); kk=2*(v1-v2)+2*(r1-r2); al=h/kk; be=2*(u2-u1)/kk
        be=-be
    u,v,rr=(u1,v1,r1) if refv==0 else (u2,v2,r2)
    A=1.0+be*be-be*be
    if bv==0: B=2.0*(be*(al-v)-u)-2.0*be*(al+rr)
    elif bv==1: B=-2.0*u+2.0*be*(al-v)-2.0*be*(al+rr)
    elif bv==2: B=2.0*be*(al-v)-2.0*u-2.0*be*(al+rr)
    elif bv==3: B=2.0*(be*(al-v)-u-be*(al+rr))
    elif bv==4: B=2.0*(-u+be*(al-v))-2.0*(al+rr)*be
    if cv==0: C=u*u+(al-v)*(al-v)-(al+rr)*(al+rr)
    elif cv==1: C=(al-v)*(al-v)+u*u-(al+rr)*(al+rr)
    elif cv==2: C=u*u+((al-v)*(al-v)-(al+rr)*(al+rr))
    elif cv==3: C=u*u-(al+rr)*(al+rr)+(al-v)*(al-v)
    D=B*B-4.0*A*C
    if not D>=0: return None
    s=sq(D)
    if rv==0: xs=[(-B-s)/(2.0*A),(-B+s)/(2.0*A)]
    else: xs=[(-B+s)/(2.0*A),(-B-s)/(2.0*A)]
    out=[]
    for x in xs:
        r=al+be*x if xv==0 else be*x+al
        if r>0: out.append((r,x))
    return min(out) if out else None
res=[]
for V in itertools.product(range(5),range(2),range(5),range(4),range(1),range(1)):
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
