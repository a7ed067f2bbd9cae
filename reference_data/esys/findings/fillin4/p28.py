import pickle, math, sys, decimal, random
import numpy as np
sys.path.insert(0,'/work/main/reference_data/esys/findings/fillin')
from oracle import fillinwp2
s1=open('p1.py').read(); exec(s1[s1.index('import decimal'):s1.index('def ulp')])
cases=pickle.load(open('c1.pkl','rb'))
random.seed(3)
X=[];Y=[]
for p1,p2,r1,r2,o in cases:
    r,x=exact(p1,p2,r1,r2)
    k1=p1[1]+r1;k2=p2[1]+r2; du=p1[0]-p2[0]
    if du==0 or k1==k2: continue
    for T in (16.0,64.0,256.0):
        o2=fillinwp2(p1,p2,[-T,0,0],[1,0,0],r1,r2)
        e=abs(float(Dm(o2[2])-r))
        if e==0: continue
        X.append([1,math.log(T),math.log(abs(k2-k1)),math.log(abs(du)),math.log(float(r))]); Y.append(math.log(e))
X=np.array(X);Y=np.array(Y)
c,res,_,_=np.linalg.lstsq(X,Y,rcond=None); print(np.round(c,2),math.sqrt(res[0]/len(Y)))
