import pickle, itertools
cases=pickle.load(open('eq3.pkl','rb'))
def n2(p): return p[0]*p[0]+p[1]*p[1]+p[2]*p[2]
def coord(E,k,piv,others):
    e1=(k+1)%3; e2=(k+2)%3
    (Ap,bp)=E[piv]; (Aj,bj)=E[others[0]]; (Al,bl)=E[others[1]]
    cp,cj,cl=Ap[e1],Aj[e1],Al[e1]
    def row(Aq,bq,cq,co):
        return [Aq[i]*(cp*co)-Ap[i]*(cq*co) for i in (e2,k)]+[bq*(cp*co)-bp*(cq*co)]
    E3=row(Aj,bj,cj,cl); E4=row(Al,bl,cl,cj)
    D=E3[1]*E4[0]-E4[1]*E3[0]; N=E3[2]*E4[0]-E4[2]*E3[0]; return N/D
for base in range(4):
  for piv in range(3):
    m=[0,0,0,0]
    for ps,r,o in cases:
        pb=ps[base]; rest=[p for i,p in enumerate(ps) if i!=base]
        E=[([pj[i]-pb[i] for i in range(3)],0.5*(n2(pj)-n2(pb))) for pj in rest]
        others=[i for i in range(3) if i!=piv]
        try: x=[coord(E,k,piv,others) for k in range(3)]
        except ZeroDivisionError: continue
        e=[x[k]==o[1][k] for k in range(3)]
        for k in range(3): m[k]+=e[k]
        m[3]+=all(e)
    print(base,piv,m)
