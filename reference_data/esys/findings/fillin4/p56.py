import pickle, math, itertools, sys
sq=math.sqrt
cp=[c for c in pickle.load(open('cp.pkl','rb')) if c[5][0]]
cases=[(c[0],c[1],c[2],c[3],c[5]) for c in cp if abs(c[5][2]-c[4][1])<1e-6]
c1s=pickle.load(open('c1.pkl','rb'))
def cand(p1,p2,r1,r2,ref,rootv,rv):
    u1,v1,u2,v2=p1[0],p1[1],p2[0],p2[1]
    n1=u1*u1+v1*v1; n2=u2*u2+v2*v2
    k1=v1+r1;k2=v2+r2;c1=n1-r1*r1;c2=n2-r2*r2
    h=c2-c1; ax=u2-u1; kk=k2-k1
    u,k,c=(u1,k1,c1) if ref==1 else (u2,k2,c2)
    A=kk; B=-2*u*kk+2*k*ax; C=kk*c-k*h
    D=B*B-4*A*C
    if not D>=0 or A==0: return None
    s=sq(D)
    if rootv==0: xs=[(-B-s)/(2*A),(-B+s)/(2*A)]
    elif rootv==1:
        q=-0.5*(B+math.copysign(s,B)); xs=[q/A,C/q]
    elif rootv==2:
        p=B/A;qq=C/A;d=p*p/4-qq; s=sq(d); xs=[-p/2-s,-p/2+s]
    out=[]
    for x in xs:
        if rv==0: r=(h-2*ax*x)/(2*kk)
        elif rv==1: r=h/(2*kk)-ax/kk*x
        elif rv==2: r=(x*x-2*u*x+c)/(2*k)
        elif rv==3: r=((x-u)*(x-u)+(c-u*u))/(2*k)
        if r>0: out.append((r,x))
    return min(out) if out else None
for name,cs in (('cp',cases),('c1',c1s)):
  for V in itertools.product((1,2),range(3),range(4)):
    n=rm=xm=0
    for p1,p2,r1,r2,o in cs:
        try: c=cand(p1,p2,r1,r2,*V)
        except ZeroDivisionError: c=None
        if c is None: continue
        n+=1; rm+=c[0]==o[2]; xm+=c[1]==o[1][0]
    print(name,V,n,rm,xm)
