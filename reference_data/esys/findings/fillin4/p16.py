import pickle, math, itertools
cases=pickle.load(open('c1.pkl','rb'))
def roots(a,b,c):
    d=b*b-4.0*a*c
    if not d>=0: return []
    s=math.sqrt(d)
    if a==0: return [-c/b] if b else []
    return [(-b-s)/(2.0*a),(-b+s)/(2.0*a)]
def cand(p1,p2,r1,r2,ref,v,w):
    u1,v1,u2,v2=p1[0],p1[1],p2[0],p2[1]
    n1=u1*u1+v1*v1; n2=u2*u2+v2*v2
    if v==0:
        e0=0.5*((n2-(r2*r2-r1*r1))-n1); ax=u2-u1; ay=v2-v1; e1=r1-r2
        kk=ay-e1; g=e0/kk; d=-ax/kk
    elif v==1:
        k1=v1+r1;k2=v2+r2
        kk=k2-k1; g=0.5*((n2-r2*r2)-(n1-r1*r1))/kk; d=-(u2-u1)/kk
    else:
        k1=v1+r1;k2=v2+r2
        kk=2.0*(k2-k1); g=((n2-r2*r2)-(n1-r1*r1))/kk; d=-2.0*(u2-u1)/kk
    u,wv,rr=(u1,v1,r1) if ref==1 else (u2,v2,r2)
    if w==0:
        # |(x,g+dx)-(u,wv)|^2 - (g+dx+rr)^2, naive
        A=1.0+d*d-d*d; B=2.0*(-u+(g-wv)*d)-2.0*d*(g+rr); C=u*u+(g-wv)*(g-wv)-(g+rr)*(g+rr)
    elif w==1:
        A=1.0+d*d-d*d; B=-2.0*u+2.0*d*(g-wv)-2.0*d*(g+rr); C=u*u+(g-wv)**2-(g+rr)**2
    elif w==2:
        A=1.0; B=-2.0*u+2.0*d*(g-wv)-2.0*d*(g+rr); C=u*u+(g-wv)*(g-wv)-(g+rr)*(g+rr)
    elif w==3:
        A=1.0; B=2.0*(-u+d*(g-wv)-d*(g+rr)); C=(u*u+(g-wv)*(g-wv))-(g+rr)*(g+rr)
    out=[]
    for x in roots(A,B,C):
        r=g+d*x
        if r>0: out.append((r,x))
    return min(out) if out else None
if __name__=='__main__':
  for ref,v,w in itertools.product((1,2),(0,1,2),(0,1,2,3)):
    n=rm=xm=0; errs=[]
    for p1,p2,r1,r2,o in cases:
        try: c=cand(p1,p2,r1,r2,ref,v,w)
        except ZeroDivisionError: c=None
        if c is None: continue
        n+=1; rm+=c[0]==o[2]; xm+=c[1]==o[1][0]; errs.append(abs(c[0]-o[2])/math.ulp(o[2]))
    errs.sort()
    print(ref,v,w,n,rm,xm,errs[n//2],errs[-3:])
