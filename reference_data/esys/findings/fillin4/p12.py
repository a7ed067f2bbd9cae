import pickle, math, decimal
import numpy as np
exec(open('p9.py').read().split('for ref,v')[0])
s1=open('p1.py').read(); exec(s1[s1.index('import decimal'):s1.index('def ulp')])
X=[];Y=[]
for p1,p2,r1,r2,o in cases:
    r,x=exact(p1,p2,r1,r2)
    e=abs(float(Dm(o[2])-r))
    if e==0: continue
    k1=p1[1]+r1;k2=p2[1]+r2; du=p1[0]-p2[0]
    if du==0 or k1==k2: continue
    X.append([1,math.log(abs(k2-k1)),math.log(abs(du)),math.log(float(r)),math.log(abs(float(x)-p1[0])+1e-9),math.log(abs(float(x)-p2[0])+1e-9)]); Y.append(math.log(e))
X=np.array(X);Y=np.array(Y)
for cols in ([0,1],[0,1,2],[0,1,2,3],[0,1,2,3,4,5]):
    c,res,_,_=np.linalg.lstsq(X[:,cols],Y,rcond=None)
    print(cols,np.round(c,2),math.sqrt(res[0]/len(Y)))
