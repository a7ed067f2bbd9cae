import pickle, math, decimal
import numpy as np
decimal.getcontext().prec=50; Dm=decimal.Decimal
from fractions import Fraction as F
L=pickle.load(open('cdu0.pkl','rb'))
rows=[]
for p1,p2,r1,r2,o in L:
    u=F(p1[0]); v1=F(p1[1]); R1=F(r1); v2=F(p2[1]); R2=F(r2)
    k1=v1+R1;k2=v2+R2
    r=F(o[2])  # library r (correctly rounded)
    w=(r+R1)**2-(r-v1)**2
    x=Dm(u.numerator)/Dm(u.denominator)-(Dm(w.numerator)/Dm(w.denominator)).sqrt()
    e=float(Dm(o[1][0])-x)
    rows.append((abs(e),e,float(u),float(k2-k1),float(r),float(w)**.5,p1[1],p2[1],r1,r2))
rows.sort(reverse=True)
for R in rows[:25]: print(' '.join('%9.2e'%z if i<2 else '%7.4f'%z for i,z in enumerate(R)))
