import pickle, math, decimal
import numpy as np
exec(open('p9.py').read().split('for ref,v')[0])
s1=open('p1.py').read(); exec(s1[s1.index('import decimal'):s1.index('def ulp')])
src=open('/work/main/reference_data/esys/findings/fillin3/wp2.py').read()
exec(src[src.index('def cand'):src.index('for nv,sv')].replace('def cand','def cwp'))
X=[];Y=[[],[],[]]
for p1,p2,r1,r2,o in cases:
    r,x=exact(p1,p2,r1,r2)
    k1=p1[1]+r1;k2=p2[1]+r2; du=p1[0]-p2[0]
    if du==0 or k1==k2: continue
    try:
        c1=cand(p1,p2,r1,r2,1,0); c2=cwp(p1,p2,(0.0,0.0),(1.0,0.0),r1,r2,0,1,1,0)
    except Exception: continue
    es=[abs(float(Dm(z)-r))+1e-19 for z in (o[2],c1[0],c2[0])]
    X.append([1,math.log(abs(k2-k1)),math.log(abs(du))])
    for i in range(3): Y[i].append(math.log(es[i]))
X=np.array(X)
for i in range(3):
    c,res,_,_=np.linalg.lstsq(X,np.array(Y[i]),rcond=None); print(np.round(c,2),math.sqrt(res[0]/len(X)))
