import pickle, math, itertools
cases=pickle.load(open('eq2.pkl','rb'))
def roots(qa,qb,qc):
    disc=qb*qb-4*qa*qc
    if disc<0: return []
    s=math.sqrt(disc)
    return [(-qb-s)/(2*qa),(-qb+s)/(2*qa),(-qb-s)/2/qa,(-qb+s)/2/qa, (-qb-s)/(qa+qa), (-qb+s)/(qa+qa)]
cnt={}
for ps,r,o in cases:
    P=[p[:2] for p in ps]; p1=P[0]
    a,b=P[1][0]-p1[0],P[1][1]-p1[1]; c,d=P[2][0]-p1[0],P[2][1]-p1[1]
    n=[x[0]*x[0]+x[1]*x[1] for x in P]
    e0=0.5*(n[1]-n[0]); f0=0.5*(n[2]-n[0])
    det=a*d-b*c
    N=[e0*d-b*f0, a*f0-e0*c]
    for k in range(3):
        pk=P[k]
        us={'u0':[N[0]-det*pk[0],N[1]-det*pk[1]], 'u1':[N[0]-pk[0]*det,N[1]-pk[1]*det]}
        for ku,u in us.items():
            qcs={'q0':u[0]*u[0]+u[1]*u[1]-det*det*r*r,'q1':u[0]*u[0]+u[1]*u[1]-(det*r)*(det*r),
                 'q2':(u[0]*u[0]+u[1]*u[1])-det*det*(r*r), 'q3':u[0]*u[0]+u[1]*u[1]-r*r*det*det}
            qas={'a0':-det*det}
            qbs={'b0':-2*det*det*r,'b1':-2*r*det*det,'b2':-(det*det*r+det*det*r)}
            for (kc,qc),(kb,qb) in itertools.product(qcs.items(),qbs.items()):
                R=roots(-det*det,qb,qc)
                for i,x in enumerate(R):
                    key=(k,ku,kc,kb,i); cnt[key]=cnt.get(key,0)+(x==o[2])
for k,v in sorted(cnt.items(),key=lambda kv:-kv[1])[:10]: print(k,v)
