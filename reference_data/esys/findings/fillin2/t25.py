import pickle
from t23 import rows2, S, C, n2
RF={
 'plain':lambda pj,p1,r: 0.5*(n2(pj)-n2(p1)),
 'pow':lambda pj,p1,r: 0.5*((n2(pj)-r*r)-(n2(p1)-r*r)),
 'seq':lambda pj,p1,r: 0.5*(n2(pj)-n2(p1)-r*r+r*r),
 'seq2':lambda pj,p1,r: 0.5*(n2(pj)-r*r-n2(p1)+r*r),
 'seq3':lambda pj,p1,r: 0.5*(n2(pj)+r*r-n2(p1)-r*r),
 'pow2':lambda pj,p1,r: 0.5*((n2(pj)-n2(p1))-(r*r-r*r)),
 'pow3':lambda pj,p1,r: 0.5*(n2(pj)-(n2(p1)+r*r-r*r)),
 'pow4':lambda pj,p1,r: 0.5*((r*r-n2(p1))-(r*r-n2(pj))),
 'pow5':lambda pj,p1,r: 0.5*(n2(pj)-r*r)-0.5*(n2(p1)-r*r),
}
for nm,rf in RF.items():
    m={}
    for bits,ps,r,o in C:
        mm=m.setdefault(bits,[0,0,0])
        for k in range(3):
            E3,E4=rows2(ps,k,lambda pj,p1:rf(pj,p1,r))
            mm[k]+=S['cross'](E3,E4)==o[1][k]
    print(nm,m)
