import pickle, itertools, math
from c2q import lin, quads, solve
cases=pickle.load(open('eq2.pkl','rb'))
for ref in range(3):
    cnt={}
    for ps,r,o in cases:
        P=[p[:2] for p in ps]; rs=[r,r,r]
        A,B,n=lin(P[0],P[1],P[2],rs,0)
        assert A[0]==o[1][0] and A[1]==o[1][1]
        QA,QB,QC=quads(A,B,P[ref],r,n[ref])
        for kc,qc in QC.items():
            R=solve(QA['a0'],QB['b0'],qc)
            cnt[kc]=cnt.get(kc,0)+(R==o[2])
        QA,QB,QC=quads(A,B,P[ref],0.0,n[ref])
        for kc,qc in QC.items():
            T=solve(QA['a0'],QB['b0'],qc)
            cnt['t'+kc]=cnt.get('t'+kc,0)+(T-r==o[2])
            T=math.sqrt(qc)
            cnt['s'+kc]=cnt.get('s'+kc,0)+(T-r==o[2])
    print(ref,cnt)
