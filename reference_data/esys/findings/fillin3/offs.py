import pickle, math
from fractions import Fraction as F
from eqq import pre, root
cp=pickle.load(open('cp.pkl','rb'))
U=math.ulp(65536.0)
def rn(a,b): # rounding error of a+b in U
    return float(F(a+b)-(F(a)+F(b)))/U
for P,r,o in cp[256.0][:30]:
    q=pre(P,r); A0,A1=q['A0'],q['A1']; x,y=P[2]; n=q['n'][2]
    R=F(o[2]); s=2*R+2*F(r); qinf=(s*s-4*F(r)**2)/4
    t1=A0*A0; t2=A1*A1; t3=-2.0*x*A0; t4=-2.0*y*A1
    s12=t1+t2; s34=t3+t4; s=s34+n; v=(s12+s)-r*r
    print('%+.3f'%(float(qinf-F(v))/U), 'rnd s12 %+.2f s34 %+.2f s %+.2f tot %+.2f'%(rn(t1,t2),rn(t3,t4),rn(s34,n),rn(s12,s)),
          ' mags %.0f %.0f %.0f'%(s12,s34,s))
