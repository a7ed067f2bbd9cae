import pickle, math
from ucand import *
sets=pickle.load(open('ucp.pkl','rb'))
for T,cs in sets.items():
    for P,rs,o in cs:
        q=parts(P,rs,0)
        qa,qb,qc=QA['a0'](q),QB['b0'](q),QC['c0'](q)
        R=solve(qa,qb,qc)
        if R!=o[2]:
            d=qb*qb-4*qa*qc
            print(T,'ulps %+.0f'%((o[2]-R)/math.ulp(R)),'qa %.3g qb %.3g qc %.3g disc %.3g'%(qa,qb,qc,d), 'rs',rs, 'roots',(-qb-math.sqrt(d))/(2*qa),(-qb+math.sqrt(d))/(2*qa))
