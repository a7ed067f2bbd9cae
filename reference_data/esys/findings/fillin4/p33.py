import pickle, math, decimal
decimal.getcontext().prec=50; Dm=decimal.Decimal
from fractions import Fraction as F
L=pickle.load(open('cdu0.pkl','rb'))
for p1,p2,r1,r2,o in L[:30]:
    u=F(p1[0]); v1=F(p1[1]); R1=F(r1); v2=F(p2[1]); R2=F(r2)
    k1=v1+R1;k2=v2+R2
    r=((v2*v2-R2*R2)-(v1*v1-R1*R1))/(2*(k2-k1))
    w=(r+R1)**2-(r-v1)**2
    x=Dm(u.numerator)/Dm(u.denominator)-(Dm(w.numerator)/Dm(w.denominator)).sqrt()
    X=o[1][0]
    print('x=%.4f u=%.4f r=%.4f  err=%.2f ulp  r exact? %s  r rel kk=%.4f'%(float(x),float(u),float(r),float((Dm(X)-x)/Dm(math.ulp(X))), F(o[2])==r, float(k2-k1)))
