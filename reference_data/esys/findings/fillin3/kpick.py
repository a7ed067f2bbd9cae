import pickle, math
from eqq import pre, root
cp=pickle.load(open('cp.pkl','rb')); eqT=pickle.load(open('eqT.pkl','rb'))
def c1(P,r,q,k):
    x,y=P[k]; A0,A1=q['A0'],q['A1']
    return root(-1.0,-2.0*r,((A0*A0+A1*A1)+((-2.0*x*A0+-2.0*y*A1)+q['n'][k]))-r*r)
def c2(P,r,q,k):
    x,y=P[k]; A0,A1=q['A0'],q['A1']
    return root(-1.0,-2.0*r,((A0*(A0-2.0*x)+A1*(A1-2.0*y))+q['n'][k])-r*r)
for name,S in (('T256',eqT[256.0]),('cp256',cp[256.0]),('T0',eqT[0.0])):
    for cn,c in (('dot',c1),('fac',c2)):
        from collections import Counter
        pat=Counter()
        for P,r,o in S:
            q=pre(P,r)
            pat[tuple(int(c(P,r,q,k)==o[2]) for k in range(3))]+=1
        print(name,cn,sorted(pat.items()))
