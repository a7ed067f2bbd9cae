import pickle, math, itertools
cases=pickle.load(open('c1.pkl','rb'))
def roots(a,b,c):
    d=b*b-4.0*a*c
    if not d>=0: return []
    s=math.sqrt(d)
    if a==0: return [-c/b] if b else []
    return [(-b-s)/(2.0*a),(-b+s)/(2.0*a)]
def cand(p1,p2,r1,r2,qv,rv):
    u1,v1,u2,v2=p1[0],p1[1],p2[0],p2[1]
    n1=u1*u1+v1*v1; n2=u2*u2+v2*v2
    k1=v1+r1;k2=v2+r2;c1=n1-r1*r1;c2=n2-r2*r2
    h=c2-c1; ax=u2-u1; kk=k2-k1
    if qv==0: A=k2-k1;B=-2*(k2*u1-k1*u2);C=k2*c1-k1*c2
    elif qv==1: A=kk; B=-2*u1*kk+2*k1*ax; C=kk*c1-k1*h
    elif qv==2: A=kk; B=-2*u2*kk+2*k2*ax; C=kk*c2-k2*h
    out=[]
    for x in roots(A,B,C):
        if rv==0: r=(h-2*ax*x)/(2*kk)
        elif rv==1: r=(x*x-2*u1*x+c1)/(2*k1)
        elif rv==2: r=(x*x-2*u2*x+c2)/(2*k2)
        elif rv==3: r=((x-u1)**2+v1*v1-r1*r1)/(2*k1)
        if r>0: out.append((r,x))
    return min(out) if out else None
for qv,rv in itertools.product((0,1,2),(0,1,2,3)):
    n=rm=xm=0; errs=[]
    for p1,p2,r1,r2,o in cases:
        try: c=cand(p1,p2,r1,r2,qv,rv)
        except ZeroDivisionError: c=None
        if c is None: continue
        n+=1; rm+=c[0]==o[2]; xm+=c[1]==o[1][0]; errs.append(abs(c[0]-o[2])/math.ulp(o[2]))
    errs.sort()
    print(qv,rv,n,rm,xm,errs[n//2],errs[-3:])
