import pickle, math, itertools, sys
sq=math.sqrt
def cand(p1,p2,r1,r2,V):
    hv,m0v,wv,refv,qv=V
    n=(0.0,1.0)
    Ax=2*(p2[0]-p1[0])+2*(r2-r1)*n[0]; Ay=2*(p2[1]-p1[1])+2*(r2-r1)*n[1]
    N1=p1[0]*p1[0]+p1[1]*p1[1]; N2=p2[0]*p2[0]+p2[1]*p2[1]
    if hv==0: h=(N2-N1)-(r2*r2-r1*r1)
    elif hv==1: h=(N2-r2*r2)-(N1-r1*r1)
    elif hv==2: h=N2-N1-r2*r2+r1*r1
    elif hv==3: h=(N2-(r2*r2-r1*r1))-N1
    AA=Ax*Ax+Ay*Ay
    if AA==0: return None
    if m0v==0: M0=(h*Ax/AA,h*Ay/AA)
    elif m0v==1: f=h/AA; M0=(f*Ax,f*Ay)
    elif m0v==2: M0=(h/AA*Ax,h/AA*Ay)
    if wv==0: w=(-Ay,Ax)
    elif wv==1: w=(Ay,-Ax)
    elif wv==2: L=sq(AA); w=(-Ay/L,Ax/L)
    elif wv==3: L=sq(AA); w=(Ay/L,-Ax/L)
    P,rr=(p1,r1) if refv==0 else (p2,r2)
    d=(M0[0]-P[0],M0[1]-P[1])
    nw=n[0]*w[0]+n[1]*w[1]; e=n[0]*M0[0]+n[1]*M0[1]+rr
    if qv==0:
        a=(w[0]*w[0]+w[1]*w[1])-nw*nw; b=2*((d[0]*w[0]+d[1]*w[1])-e*nw); c=(d[0]*d[0]+d[1]*d[1])-e*e
    else:
        a=w[0]*w[0]+w[1]*w[1]-nw*nw; b=2*(d[0]*w[0]+d[1]*w[1])-2*e*nw; c=d[0]*d[0]+d[1]*d[1]-e*e
    if a==0: return None
    D=b*b-4*a*c
    if not D>=0: return None
    s=sq(D); out=[]
    for t in ((-b-s)/(2*a),(-b+s)/(2*a)):
        M=(M0[0]+t*w[0],M0[1]+t*w[1]); r=n[0]*M[0]+n[1]*M[1]
        if r>0: out.append((r,M))
    return min(out) if out else None
if __name__=='__main__':
    cases=pickle.load(open(sys.argv[1],'rb'))
    res=[]
    for V in itertools.product(range(4),range(3),range(4),range(2),range(2)):
        n=rm=xm=0
        for c in cases:
            p1,p2,r1,r2,o=c[:5]
            cc=cand(p1,p2,r1,r2,V)
            if cc is None: continue
            n+=1; rm+=cc[0]==o[2]; xm+=cc[1][0]==o[1][0]
        res.append((rm+xm,V,n,rm,xm))
    res.sort(reverse=True)
    for r in res[:8]: print(r)
