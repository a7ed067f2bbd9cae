import pickle, math
from c3diag import coord, n2
cases=pickle.load(open('eq3.pkl','rb'))
RF={
 'plain':lambda pj,p1,r: 0.5*(n2(pj)-n2(p1)),
 'pow':lambda pj,p1,r: 0.5*((n2(pj)-r*r)-(n2(p1)-r*r)),
 'seq':lambda pj,p1,r: 0.5*(n2(pj)-n2(p1)-r*r+r*r),
 'seq2':lambda pj,p1,r: 0.5*(n2(pj)-r*r-n2(p1)+r*r),
 'seq3':lambda pj,p1,r: 0.5*(n2(pj)+r*r-n2(p1)-r*r),
 'seq4':lambda pj,p1,r: 0.5*(r*r-r*r+n2(pj)-n2(p1)),
 'half':lambda pj,p1,r: 0.5*n2(pj)-0.5*r*r-0.5*n2(p1)+0.5*r*r,
 'plus':lambda pj,p1,r: 0.5*((n2(pj)-n2(p1))+(r*r-r*r)),
}
for rn,rf in RF.items():
    m=[0,0,0,0]
    for ps,r,o in cases:
        p1=ps[0]
        E=[([pj[i]-p1[i] for i in range(3)],rf(pj,p1,r)) for pj in ps[1:]]
        x=[coord(E,k,None) for k in range(3)]
        e=[x[k]==o[1][k] for k in range(3)]
        for k in range(3): m[k]+=e[k]
        m[3]+=all(e)
    print(rn,m)
