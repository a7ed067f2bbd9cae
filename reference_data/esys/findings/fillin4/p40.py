import pickle, math, sys, decimal
sys.path.insert(0,'/work/main/reference_data/esys/findings/fillin')
from oracle import fillinwp2
s1=open('p1.py').read(); exec(s1[s1.index('import decimal'):s1.index('def ulp')])
L=pickle.load(open('cdu0.pkl','rb'))
for p1,p2,r1,r2,o in L[:8]:
    for dd in (0.0,2.0**-40,2.0**-20,2.0**-8):
        q=[p2[0]+dd,p2[1],0]
        o2=fillinwp2(p1,q,[0,0,0],[1,0,0],r1,r2)
        if dd>0:
            r,x=exact(p1,q,r1,r2); ex=float(Dm(o2[1][0])-x); er=float(Dm(o2[2])-r)
        else: ex=er=0
        print('%g %r %r  ex=%.2e er=%.2e'%(dd,o2[1][0],o2[2],ex,er))
    print()
