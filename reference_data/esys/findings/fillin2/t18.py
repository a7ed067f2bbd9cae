exec(open('t12.py').read().split('print(pts)')[0])
from c3diag import n2
def mk(rowf, stage=0):
    def coord(ps,k):
        p1=ps[0]; E=[]
        for pj in ps[1:]:
            d=[(pj[i]-p1[i]) for i in range(3)]; E.append((d,0.5*(n2(pj)-n2(p1))))
        e1=(k+1)%3; e2=(k+2)%3
        (Ap,bp),(Aj,bj),(Al,bl)=E
        cp,cj,cl=Ap[e1],Aj[e1],Al[e1]
        E3=rowf(Aj,bj,cj,cl,Ap,bp,cp,(e2,k)); E4=rowf(Al,bl,cl,cj,Ap,bp,cp,(e2,k))
        D=E3[1]*E4[0]-E4[1]*E3[0]; N=E3[2]*E4[0]-E4[2]*E3[0]; return N/D
    return coord
R={
'pm1':lambda Aq,bq,cq,co,Ap,bp,cp,ix:[Aq[i]*(cp*co)-Ap[i]*(cq*co) for i in ix]+[bq*(cp*co)-bp*(cq*co)],
'pm7':lambda Aq,bq,cq,co,Ap,bp,cp,ix:[(Aq[i]*cp-Ap[i]*cq)*co for i in ix]+[(bq*cp-bp*cq)*co],
'pm0':lambda Aq,bq,cq,co,Ap,bp,cp,ix:[(Aq[i]*cp)*co-(Ap[i]*cq)*co for i in ix]+[(bq*cp)*co-(bp*cq)*co],
'pmA':lambda Aq,bq,cq,co,Ap,bp,cp,ix:[(Aq[i]*co)*cp-(Ap[i]*co)*cq for i in ix]+[(bq*co)*cp-(bp*co)*cq],
'pmB':lambda Aq,bq,cq,co,Ap,bp,cp,ix:[Aq[i]*(co*cp)-Ap[i]*(cq*co) for i in ix]+[bq*(co*cp)-bp*(cq*co)],
'pmC':lambda Aq,bq,cq,co,Ap,bp,cp,ix:[(cp*co)*Aq[i]-(cq*co)*Ap[i] for i in ix]+[(cp*co)*bq-(cq*co)*bp],
'pmD':lambda Aq,bq,cq,co,Ap,bp,cp,ix:[(Aq[i]*cp)*co-(Ap[i]*co)*cq for i in ix]+[(bq*cp)*co-(bp*co)*cq],
'pmE':lambda Aq,bq,cq,co,Ap,bp,cp,ix:[(Aq[i]*co)*cp-(Ap[i]*cq)*co for i in ix]+[(bq*co)*cp-(bp*cq)*co],
}
def probe(f,j=2,k=0,comp=2):
    good=0;tot=0
    P=build(j,k) if (j,k)!=(2,0) else pts
    for e in range(1040,1068):
        q=[list(p) for p in P]; q[j][k]=2.0**-e
        o=fillin3(*q,rr,rr,rr,rr)
        try: x=f(q,comp)
        except ZeroDivisionError: x=None
        tot+=1; good+=o[1][comp]==x
    return good,tot
if __name__=="__main__":
    for n,rf in R.items(): print(n,probe(mk(rf)))
