import pickle, math, itertools, sys
sq=math.sqrt
def coefs(u,v,rr,cv):
    k=v+rr
    if cv==0: return (1/(2*k), -2*u/(2*k), (u*u+v*v-rr*rr)/(2*k))
    if cv==1: return (0.5/k, -u/k, 0.5*(u*u+v*v-rr*rr)/k)
    if cv==2: a=1/(2*k); return (a, -2*u*a, (u*u+v*v-rr*rr)*a)
    if cv==3: a=1/(2*k); return (a, -2*u*a, u*u*a+(v-rr)/2)
    if cv==4: a=1/(2*k); return (a, -2*a*u, a*u*u+(v-rr)/2)
    if cv==5: return (1/(2*k), -u/k, (u*u+v*v-rr*rr)/(2*k))
    if cv==6: return (1/(2*k), -2*u/(2*k), (u*u+(v*v-rr*rr))/(2*k))
    if cv==7: return (1/(2*k), -2*u/(2*k), u*u/(2*k)+(v-rr)/2)
    if cv==8: return (1/(2*k), -u/k, u*u/(2*k)+(v-rr)/2)
    if cv==9: return (1/(2*k), -2*u/(2*k), (u*u+(v-rr)*(v+rr))/(2*k))
    if cv==10: k2=2*v+2*rr; return (1/k2, -2*u/k2, (u*u+v*v-rr*rr)/k2)
def roots(A,B,C,rv):
    d=B*B-4*A*C
    if not d>=0: return []
    s=sq(d)
    if rv==0: return [(-B-s)/(2*A),(-B+s)/(2*A)]
    if rv==1: return [(-B-s)/2/A,(-B+s)/2/A]
    if rv==2: p=B/A;q=C/A;d=p*p/4-q
    if rv==2:
        if d<0: return []
        s=sq(d); return [-p/2-s,-p/2+s]
    if rv==3:
        q=-0.5*(B+math.copysign(s,B)); return [q/A,C/q]
def cand(p1,p2,r1,r2,cv,sv,rv,ev):
    c1=coefs(p1[0],p1[1],r1,cv); c2=coefs(p2[0],p2[1],r2,cv)
    if sv==0: A,B,C=c1[0]-c2[0],c1[1]-c2[1],c1[2]-c2[2]
    else: A,B,C=c2[0]-c1[0],c2[1]-c1[1],c2[2]-c1[2]
    out=[]
    try: xs=roots(A,B,C,rv)
    except ZeroDivisionError: return None
    for x in xs:
        a,b,c=c1 if ev in (0,2) else c2
        r=(a*x+b)*x+c if ev<2 else a*x*x+b*x+c
        if r>0: out.append((r,x))
    return min(out) if out else None
if __name__=='__main__':
    cases=pickle.load(open(sys.argv[1],'rb'))
    res=[]
    for cv,sv,rv,ev in itertools.product(range(11),(0,1),range(4),range(4)):
        n=rm=xm=0
        for c in cases:
            p1,p2,r1,r2,o=c[:5]
            cc=cand(p1,p2,r1,r2,cv,sv,rv,ev)
            if cc is None: continue
            n+=1; rm+=cc[0]==o[2]; xm+=cc[1]==o[1][0]
        res.append((rm+xm,cv,sv,rv,ev,n,rm,xm))
    res.sort(reverse=True)
    for r in res[:10]: print(r)
