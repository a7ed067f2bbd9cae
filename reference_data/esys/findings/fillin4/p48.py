import pickle, math, sys, random
import numpy as np
from fractions import Fraction as F
sys.path.insert(0,'/work/main/reference_data/esys/findings/fillin')
from oracle import fillinwp2
random.seed(11)
g=2.0**-8; rows=[]
nx=math.nextafter
while len(rows)<600:
    u=random.randint(-200,200)*g
    p1=[u, random.randint(30,200)*g,0.0]; p2=[u, random.randint(30,200)*g,0.0]
    r1=random.randint(5,100)*g; r2=random.randint(5,100)*g
    if r1>=p1[1] or r2>=p2[1]: continue
    if abs(p1[1]-p2[1])<r1+r2: continue
    o=fillinwp2(p1,p2,[0.0,0.0,0.0],[1.0,0.0,0.0],r1,r2)
    if not o[0]: continue
    X=o[1][0]; R=o[2]
    # exact x given exact r
    v1,v2=p1[1],p2[1]
    k1=F(v1)+F(r1);k2=F(v2)+F(r2)
    re=((F(v2)**2-F(r2)**2)-(F(v1)**2-F(r1)**2))/(2*(k2-k1))
    W=(re+F(r1))**2-(re-F(v1))**2
    xe=u-math.sqrt(float(W))  # approx
    # precise error via high precision
    import decimal; decimal.getcontext().prec=40
    xd=decimal.Decimal(u)-(decimal.Decimal(W.numerator)/decimal.Decimal(W.denominator)).sqrt()
    err=float(decimal.Decimal(X)-xd)
    rows.append((err,u,float(k1),float(k2),float(re),float(W)**.5,v1,v2,r1,r2))
pickle.dump(rows,open('du0err.pkl','wb'))
E=np.array([abs(r[0]) for r in rows])+1e-19
def fit(names,cols):
    X=np.column_stack([np.ones(len(rows))]+[np.log(np.abs(c)+1e-12) for c in cols])
    c,res,_,_=np.linalg.lstsq(X,np.log(E),rcond=None); print(names,np.round(c,2),math.sqrt(res[0]/len(rows)))
R=np.array(rows)
fit('u',[R[:,1]])
fit('u k1 k2',[R[:,1],R[:,2],R[:,3]])
fit('u k1 k2 r s',[R[:,1],R[:,2],R[:,3],R[:,4],R[:,5]])
fit('u kk',[R[:,1],R[:,3]-R[:,2]])
