from t22 import *
def rows2(ps,k,rhs):
    p1=ps[0]
    E=[([pj[i]-p1[i] for i in range(3)],rhs(pj,p1)) for pj in ps[1:]]
    e1=(k+1)%3; e2=(k+2)%3
    (Ap,bp),(Aj,bj),(Al,bl)=E
    cp,cj,cl=Ap[e1],Aj[e1],Al[e1]
    def row(Aq,bq,cq,co):
        return [Aq[i]*(cp*co)-Ap[i]*(cq*co) for i in (e2,k)]+[bq*(cp*co)-bp*(cq*co)]
    return row(Aj,bj,cj,cl), row(Al,bl,cl,cj)
def rel(pj,p1):
    d=[pj[i]-p1[i] for i in range(3)]; return 0.5*n2(d)
m={}
for bits,ps,r,o in C:
    mm=m.setdefault(bits,[0,0,0])
    for k in range(3):
        E3,E4=rows2(ps,k,rel)
        v=ps[0][k]+S['cross'](E3,E4)
        mm[k]+=v==o[1][k]
print('rel',m)
