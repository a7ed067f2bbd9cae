# refine cof2: expanded numerator; try D forms and stage-1 product orders
import pickle, itertools
from common import *
C8=pickle.load(open('/tmp/f5/b8.pkl','rb')); CG=pickle.load(open('/tmp/f5/eq.pkl','rb'))
def rows(ps):
    p1=ps[0]
    return [[pj[i]-p1[i] for i in range(3)]+[0.5*(n2(pj)-n2(p1))] for pj in ps[1:]]
def sc(x,ca,cb,o):
    return x*(ca*cb) if o==0 else ((x*ca)*cb if o==1 else (x*cb)*ca)
def cand(ps,k,dv,o,nv):
    a2,a3,a4=rows(ps); u=(k+1)%3; w=(k+2)%3
    c2,c3,c4=a2[u],a3[u],a4[u]
    R2=[sc(x,c3,c4,o) for x in a2]; R3=[sc(x,c2,c4,o) for x in a3]; R4=[sc(x,c2,c3,o) for x in a4]
    E3w=R3[w]-R2[w]; E4w=R4[w]-R2[w]
    def ex(i,f):
        if f==0: return R3[i]*E4w-R2[i]*E4w-R4[i]*E3w+R2[i]*E3w
        if f==1: return (R3[i]*E4w-R2[i]*E4w)-(R4[i]*E3w-R2[i]*E3w)
        if f==2: return R3[i]*E4w-R4[i]*E3w-R2[i]*E4w+R2[i]*E3w
        if f==3: return (R3[i]-R2[i])*E4w-(R4[i]-R2[i])*E3w
        if f==4: return E4w*R3[i]-E4w*R2[i]-E3w*R4[i]+E3w*R2[i]
        if f==5: return R3[i]*E4w-R2[i]*E4w+R2[i]*E3w-R4[i]*E3w
    D=ex(k,dv); N=ex(3,nv)
    return N/D
res=[]
for dv,o,nv in itertools.product(range(6),range(3),range(6)):
    out=[]
    for C in (C8,CG):
        m=[0,0,0,0]
        for ps,rs,oo in C:
            al=True
            for k in range(3):
                try: e=cand(ps,k,dv,o,nv)==oo[1][k]
                except ZeroDivisionError: e=False
                m[k]+=e; al&=e
            m[3]+=al
        out.append(m)
    res.append((sum(out[1]),dv,o,nv,out))
res.sort(reverse=True)
for r in res[:12]: print(r)
