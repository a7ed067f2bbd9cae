import pickle, math
from collections import Counter
cases=pickle.load(open('eq3.pkl','rb'))
def n2(p): return p[0]*p[0]+p[1]*p[1]+p[2]*p[2]
def coord(E,k,rf):
    e1=(k+1)%3; e2=(k+2)%3
    (Ap,bp),(Aj,bj),(Al,bl)=E
    cp,cj,cl=Ap[e1],Aj[e1],Al[e1]
    def row(Aq,bq,cq,co):
        return [Aq[i]*(cp*co)-Ap[i]*(cq*co) for i in (e2,k)]+[bq*(cp*co)-bp*(cq*co)]
    E3=row(Aj,bj,cj,cl); E4=row(Al,bl,cl,cj)
    D=E3[1]*E4[0]-E4[1]*E3[0]; N=E3[2]*E4[0]-E4[2]*E3[0]; return N/D
RF={
 'r0':lambda pj,p1,d: 0.5*(n2(pj)-n2(p1)),
 'r1':lambda pj,p1,d: 0.5*n2(pj)-0.5*n2(p1),
 'r2':lambda pj,p1,d: 0.5*((pj[0]*pj[0]-p1[0]*p1[0])+(pj[1]*pj[1]-p1[1]*p1[1])+(pj[2]*pj[2]-p1[2]*p1[2])),
 'r5':lambda pj,p1,d: 0.5*(d[0]*d[0]+d[1]*d[1]+d[2]*d[2])+(d[0]*p1[0]+d[1]*p1[1]+d[2]*p1[2]),
 'r6':lambda pj,p1,d: 0.5*((pj[0]*pj[0]+pj[1]*pj[1]+pj[2]*pj[2])-(p1[0]*p1[0]+p1[1]*p1[1]+p1[2]*p1[2])),
 'r7':lambda pj,p1,d: (n2(pj)-n2(p1))/2,
 'rel':lambda pj,p1,d: 0.5*(d[0]*d[0]+d[1]*d[1]+d[2]*d[2]),
}
for rn,rf in RF.items():
    m=[0,0,0,0]; U=Counter()
    for ps,r,o in cases:
        p1=ps[0]
        E=[]
        for pj in ps[1:]:
            d=[pj[i]-p1[i] for i in range(3)]
            E.append((d,rf(pj,p1,d)))
        x=[coord(E,k,rf) for k in range(3)]
        if rn=='rel': x=[x[k]+p1[k] for k in range(3)]
        e=[x[k]==o[1][k] for k in range(3)]
        for k in range(3):
            m[k]+=e[k]; U[min(int(round(abs(x[k]-o[1][k])/math.ulp(o[1][k]))),9)]+=1
        m[3]+=all(e)
    print(rn,m,sorted(U.items()))
