import pickle, math, itertools
cases=pickle.load(open('c1.pkl','rb'))
def roots(a,b,c):
    d=b*b-4.0*a*c
    if not d>=0: return []
    s=math.sqrt(d)
    if a==0: return [-c/b] if b else []
    return [(-b-s)/(2.0*a),(-b+s)/(2.0*a)]
def cand(p1,p2,r1,r2,ref,v):
    u1,v1,u2,v2=p1[0],p1[1],p2[0],p2[1]
    n1=u1*u1+v1*v1; n2=u2*u2+v2*v2
    # row: 2(u2-u1) x + 2[(v2+r2)-(v1+r1)] r = (n2-r2^2)-(n1-r1^2)   (y=r)
    if v==0:
        e0=0.5*((n2-(r2*r2-r1*r1))-n1); ax=u2-u1; ay=v2-v1; e1=r1-r2
        # ax x + ay r = e0 + e1 r  -> (ay-e1) r = e0 - ax x
        kk=ay-e1; g=e0/kk; d=-ax/kk
    else:
        k1=v1+r1;k2=v2+r2
        kk=k2-k1; g=0.5*((n2-r2*r2)-(n1-r1*r1))/kk; d=-(u2-u1)/kk
    u,w,rr=(u1,v1,r1) if ref==1 else (u2,v2,r2)
    # (x-u)^2 + (g+d x - w)^2 = (g + d x + rr)^2
    # x^2 -2u x + u^2 + w^2 - rr^2 - 2 (g+d x)(w+rr) = 0
    k=w+rr
    A=1.0; B=-2.0*u-2.0*d*k; C=u*u+w*w-rr*rr-2.0*g*k
    out=[]
    for x in roots(A,B,C):
        r=g+d*x
        if r>0: out.append((r,x))
    return min(out) if out else None
for ref,v in itertools.product((1,2),(0,1)):
    n=rm=xm=0; errs=[]
    for p1,p2,r1,r2,o in cases:
        try: c=cand(p1,p2,r1,r2,ref,v)
        except ZeroDivisionError: c=None
        if c is None: continue
        n+=1; rm+=c[0]==o[2]; xm+=c[1]==o[1][0]; errs.append(abs(c[0]-o[2])/math.ulp(o[2]))
    errs.sort()
    print(ref,v,n,rm,xm,errs[n//2],errs[-3:])
