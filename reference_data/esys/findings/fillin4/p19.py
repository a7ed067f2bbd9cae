import pickle, math
from fractions import Fraction as F
out=pickle.load(open('c0.pkl','rb'))
for p1,p2,r1,r2,eps,o,o2 in out[:25]:
    u1,v1,u2,v2=map(F,(p1[0],p1[1],p2[0],p2[1])); R1=F(r1);R2=F(r2)
    x=((u2*u2+v2*v2-R2*R2)-(u1*u1+v1*v1-R1*R1))/(2*(u2-u1))
    r=((x-u1)**2+v1*v1-R1*R1)/(2*(v1+R1))
    print('%8.3f %8.3f  ex=%8.2f er=%8.2f  |M| %s'%(float(x),float(r),float((F(o[1][0])-x)/F(math.ulp(o[1][0]))),float((F(o[2])-r)/F(math.ulp(o[2]))), o[1][1]==o[2]))
