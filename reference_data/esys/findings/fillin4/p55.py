import pickle, math
from fractions import Fraction as F
cp=[c for c in pickle.load(open('cp.pkl','rb')) if c[5][0]]
for p1,p2,r1,r2,(X,R),o in cp:
    if o[2]==R and o[1][0]==X: continue
    if abs(o[2]-R)>1e-6: continue
    u1,v1,u2,v2=p1[0],p1[1],p2[0],p2[1]
    k1=v1+r1;k2=v2+r2;c1=u1*u1+v1*v1-r1*r1;c2=u2*u2+v2*v2-r2*r2
    A=k2-k1;B=-2*(k2*u1-k1*u2);C=k2*c1-k1*c2
    xs=sorted([(-B-math.sqrt(B*B-4*A*C))/(2*A),(-B+math.sqrt(B*B-4*A*C))/(2*A)],key=lambda z:abs(z-X))
    rf=(xs[1]*xs[1]-2*u1*xs[1]+c1)/(2*k1)
    print('dx=%.2e  dr=%.2e  x_far=%8.3f r_far=%9.3f  dx/eps/|xfar|=%.2f'%(o[1][0]-X,o[2]-R,xs[1],rf,abs(o[1][0]-X)/2.2e-16/abs(xs[1])))
