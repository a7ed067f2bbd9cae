import pickle, math
from fractions import Fraction as F
from eqq import pre
cs=pickle.load(open('pyth.pkl','rb'))
for P,r,o in cs[:25]:
    q=pre(P,r)
    A=(F(q['A0']),F(q['A1']))
    rho2=(A[0]-F(P[0][0]))**2+(A[1]-F(P[0][1]))**2
    qex=rho2-F(r)**2
    R=F(o[2]); s=2*R+2*F(r); qinf=(s*s-4*F(r)**2)/4
    err=qinf-qex
    det=q['det']; N=q['Nx']
    # express error in ulps of various magnitudes
    e=float(err)
    print('T~%6.0f det=%.4g Nx=%.4g  err=%.3e  err/ulp(Nx^2/det^2)=%.3f err/ulp(A^2)=%.3f  err*det^2/ulp(Nx^2)=%.3f'%(
        P[0][0],det,N,e,e/math.ulp(q['A0']**2),e/math.ulp(q['A0']**2),e*det*det/math.ulp(N*N)))
