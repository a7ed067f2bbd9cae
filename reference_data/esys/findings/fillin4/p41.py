import pickle, math, decimal
decimal.getcontext().prec=50; Dm=decimal.Decimal
from fractions import Fraction as F
L=pickle.load(open('cdu0.pkl','rb'))
sq=math.sqrt
E={'lib':[],'nat':[],'par':[],'xq':[]}
for p1,p2,r1,r2,o in L:
    u=p1[0]; v1,v2=p1[1],p2[1]; R=o[2]
    k1=v1+r1;k2=v2+r2; kk=k2-k1
    uF=F(u); w=(F(R)+F(r1))**2-(F(R)-F(v1))**2
    x=Dm(uF.numerator)/Dm(uF.denominator)-(Dm(w.numerator)/Dm(w.denominator)).sqrt()
    n1=u*u+v1*v1; n2=u*u+v2*v2; c1=n1-r1*r1;c2=n2-r2*r2
    C=u*u+(R-v1)**2-(R+r1)**2; nat=(2*u-sq(4*u*u-4*C))/2
    a1=1/(2*k1);b1=-2*u/(2*k1);cc1=c1/(2*k1); a2=1/(2*k2);b2=-2*u/(2*k2);cc2=c2/(2*k2)
    AA=a1-a2;BB=b1-b2;CC=cc1-cc2
    par=min((-BB-sq(BB*BB-4*AA*CC))/(2*AA),(-BB+sq(BB*BB-4*AA*CC))/(2*AA))
    A=k2-k1; B=-2*(k2*u-k1*u); Cq=k2*c1-k1*c2
    xq=min((-B-sq(B*B-4*A*Cq))/(2*A),(-B+sq(B*B-4*A*Cq))/(2*A))
    for k,v in (('lib',o[1][0]),('nat',nat),('par',par),('xq',xq)):
        E[k].append(abs(float(Dm(v)-x)))
for k,v in E.items():
    v.sort(); print(k,'%.2e %.2e %.2e'%(v[100],v[180],v[-1]))
