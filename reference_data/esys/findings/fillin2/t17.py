exec(open('t12.py').read().split('print(pts)')[0])
from fractions import Fraction as Fr
from c3diag import n2
def ND(ps,k):
    p1=ps[0]; E=[]
    for pj in ps[1:]:
        d=[(pj[i]-p1[i]) for i in range(3)]; E.append((d,0.5*(n2(pj)-n2(p1))))
    e1=(k+1)%3; e2=(k+2)%3
    (Ap,bp),(Aj,bj),(Al,bl)=E
    cp,cj,cl=Ap[e1],Aj[e1],Al[e1]
    def row(Aq,bq,cq,co):
        return [Aq[i]*(cp*co)-Ap[i]*(cq*co) for i in (e2,k)]+[bq*(cp*co)-bp*(cq*co)]
    E3=row(Aj,bj,cj,cl); E4=row(Al,bl,cl,cj)
    D=E3[1]*E4[0]-E4[1]*E3[0]; N=E3[2]*E4[0]-E4[2]*E3[0]; return N,D,E3,E4
U=2.0**-1074
for e in range(1050,1071,2):
    q=[list(p) for p in pts]; q[2][0]=2.0**-e
    o=fillin3(*q,rr,rr,rr,rr)
    N,D,E3,E4=ND(q,2)
    print(e, o[0], Fr(o[1][2]).limit_denominator(100000) if o[0] else None, N/U, D/U, [x/U for x in E4])
