import pickle, math, sys, decimal
sys.path.insert(0,'/work/main/reference_data/esys/findings/fillin')
from oracle import fillinwp2
s1=open('p1.py').read(); exec(s1[s1.index('import decimal'):s1.index('def ulp')])
cases=pickle.load(open('c1.pkl','rb'))
import statistics
for qx in (0.0,1.0,4.0,16.0,64.0,256.0):
    errs=[]
    for p1,p2,r1,r2,o in cases[:100]:
        r,x=exact(p1,p2,r1,r2)
        o2=fillinwp2(p1,p2,[qx,0,0],[1,0,0],r1,r2)
        errs.append(abs(float(Dm(o2[2])-r)))
    errs.sort(); print(qx, '%.2e %.2e %.2e'%(errs[50],errs[90],errs[99]))
