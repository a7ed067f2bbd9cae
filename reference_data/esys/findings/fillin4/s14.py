import pickle, math, itertools
sq=math.sqrt
G=pickle.load(open('cgar.pkl','rb'))
c1=pickle.load(open('c1.pkl','rb'))
exec(open('s12.py').read().split('res=[]')[0].split('def cand')[0])
src=open('s12.py').read().split('res=[]')[0]
src=src[src.index('def cand'):]
src=src.replace("""    s=sq(Dq); out=[]
    for x in ((-B-s)/(2.0*A),(-B+s)/(2.0*A)):""","""    s=sq(Dq); out=[]
    q=-0.5*(B+math.copysign(s,B))
    for x in (q/A,C/q):""")
exec(src)
def xq(p1,p2,r1,r2,V):
    ref,sv=V
    u1,v1,u2,v2=p1[0],p1[1],p2[0],p2[1]
    k1=v1+r1;k2=v2+r2;c1_=u1*u1+v1*v1-r1*r1;c2_=u2*u2+v2*v2-r2*r2
    h=c2_-c1_; ax=u2-u1; kk=k2-k1
    if ref==0: A=k2-k1;B=-2*(k2*u1-k1*u2);C=k2*c1_-k1*c2_
    else: A=kk; B=-2*u1*kk+2*k1*ax; C=kk*c1_-k1*h
    d=B*B-4*A*C
    if not d>=0: return None
    s=sq(d); q=-0.5*(B+math.copysign(s,B))
    xs=[q/A,C/q] if A!=0 else [C/q]
    out=[]
    for x in xs:
        r=(h-2*ax*x)/(2*kk) if sv==0 else h/(2*kk)-ax/kk*x
        if r>0: out.append((r,x))
    return min(out) if out else None
for name,f,VS in (('stable-xparam',cand,list(itertools.product(range(4),range(2),range(3),(0,1,7),(0,3,6),range(2)))),('stable-X1',xq,list(itertools.product(range(2),range(2))))):
    res=[]
    for V in VS:
        mg=mx=0; mr=0
        for p1,p2,r1,r2,a in G:
            if not a[0]: continue
            try: c=f(p1,p2,r1,r2,V)
            except (ZeroDivisionError,OverflowError): c=None
            if c: mg+=c[1]==a[1][0]; mr+=c[0]==a[2]
        for p1,p2,r1,r2,o in c1:
            try: c=f(p1,p2,r1,r2,V)
            except (ZeroDivisionError,OverflowError): c=None
            if c: mx+=c[1]==o[1][0]; mr+=c[0]==o[2]
        res.append((mg,mx,mr,V))
    res.sort(reverse=True); print(name,res[:5])
