# does a centre A' within +-4 ulp of the output centre reproduce the library's r with a simple qc form?
import pickle, math
from eqq import pre, root
cp=pickle.load(open('cp.pkl','rb')); eqT=pickle.load(open('eqT.pkl','rb'))
def nx(v,k):
    for _ in range(abs(k)): v=math.nextafter(v,math.inf if k>0 else -math.inf)
    return v
forms={'dot':lambda A0,A1,x,y,n:(A0*A0+A1*A1)+((-2.0*x*A0+-2.0*y*A1)+n),
       'fac':lambda A0,A1,x,y,n:(A0*(A0-2.0*x)+A1*(A1-2.0*y))+n,
       'dot2':lambda A0,A1,x,y,n:((A0*A0+A1*A1)-2.0*(x*A0+y*A1))+n}
for name,S in (('cp256',cp[256.0][:80]),('T256',eqT[256.0][:80])):
    for fn,f in forms.items():
        hitk=[0,0,0]; anyk=0
        for P,r,o in S:
            q=pre(P,r); got=False
            for k in range(3):
                x,y=P[k]; h=False
                for i in range(-4,5):
                    for j in range(-4,5):
                        if root(-1.0,-2.0*r,f(nx(q['A0'],i),nx(q['A1'],j),x,y,q['n'][k])-r*r)==o[2]: h=True
                hitk[k]+=h; got|=h
            anyk+=got
        print(name,fn,hitk,anyk,len(S))
