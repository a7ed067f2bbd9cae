import pickle, math, sys, decimal
import numpy as np
sys.path.insert(0,'/work/main/reference_data/esys/findings/fillin')
from oracle import fillinwp2
s1=open('p1.py').read(); exec(s1[s1.index('import decimal'):s1.index('def ulp')])
cases=pickle.load(open('c1.pkl','rb'))
T=256.0
X=[];Y=[];Yx=[]
for p1,p2,r1,r2,o in cases:
    r,x=exact(p1,p2,r1,r2)
    k1=p1[1]+r1;k2=p2[1]+r2; du=p2[0]-p1[0]; kk=k2-k1
    if du==0 or kk==0: continue
    o2=fillinwp2(p1,p2,[-T,0,0],[1,0,0],r1,r2)
    e=abs(float(Dm(o2[2])-r)); ex=abs(float(Dm(o2[1][0])+Dm(T)-x))
    if e==0 or ex==0: continue
    X.append([1,math.log(abs(kk)),math.log(abs(du)),math.log(k1),math.log(k2),math.log(float(r))]); Y.append(math.log(e)); Yx.append(math.log(ex))
X=np.array(X)
for YY in (Y,Yx):
  for cols in ([0,1,2],[0,1,2,3,4],[0,1,2,3,4,5]):
    c,res,_,_=np.linalg.lstsq(X[:,cols],np.array(YY),rcond=None); print(cols,np.round(c,2),'%.2f'%math.sqrt(res[0]/len(YY)), 'const->',math.exp(c[0])/(T*T*2.2e-16))
