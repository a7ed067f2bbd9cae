import pickle, math
cases=pickle.load(open('c1.pkl','rb'))
sq=math.sqrt
def roots(a,b,c):
    d=b*b-4.0*a*c
    if d<0: return []
    s=sq(d)
    if a==0: return [-c/b] if b!=0 else []
    return [(-b-s)/(2.0*a),(-b+s)/(2.0*a)]
def candX(p1,p2,r1,r2,ref):
    u1,v1,u2,v2=p1[0],p1[1],p2[0],p2[1]
    k1=v1+r1;k2=v2+r2;c1=u1*u1+v1*v1-r1*r1;c2=u2*u2+v2*v2-r2*r2
    A=k2-k1;B=-2*(k2*u1-k1*u2);C=k2*c1-k1*c2
    out=[]
    for x in roots(A,B,C):
        if ref==1: r=(x*x-2*u1*x+c1)/(2*k1)
        else: r=(x*x-2*u2*x+c2)/(2*k2)
        if r>0: out.append((r,x))
    return min(out) if out else None
def candR(p1,p2,r1,r2,ref):
    u1,v1,u2,v2=p1[0],p1[1],p2[0],p2[1]
    # linear: -2x(u1-u2) + (c1-c2) = 2r(k1-k2)  -> x = al + be r
    k1=v1+r1;k2=v2+r2;c1=u1*u1+v1*v1-r1*r1;c2=u2*u2+v2*v2-r2*r2
    al=(c1-c2)/(2*(u1-u2)); be=-(k1-k2)/(u1-u2)
    u,v,rr=(u1,v1,r1) if ref==1 else (u2,v2,r2)
    # (al+be r-u)^2 + (r-v)^2 = (r+rr)^2 -> be^2 r^2 + (2be(al-u) -2v -2rr) r + (al-u)^2+v^2-rr^2
    w=al-u
    out=[]
    for r in roots(be*be, 2*be*w-2*v-2*rr, w*w+v*v-rr*rr):
        if r>0: out.append((r,al+be*r))
    return min(out) if out else None
for name,f in (('X1',lambda *a:candX(*a,1)),('X2',lambda *a:candX(*a,2)),('R1',lambda *a:candR(*a,1)),('R2',lambda *a:candR(*a,2))):
    nr=nx=0;errs=[]
    for p1,p2,r1,r2,o in cases:
        c=f(p1,p2,r1,r2)
        if c is None: continue
        nr+=c[0]==o[2]; nx+=c[1]==o[1][0]
        errs.append(abs(c[0]-o[2])/math.ulp(o[2]))
    errs.sort()
    print(name,nr,nx,len(cases),errs[len(errs)//2],errs[-5:])
