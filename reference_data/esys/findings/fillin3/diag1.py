import pickle, math
from fractions import Fraction as F
from eqq import S, pre, root
U=math.ulp(65536.0)
for P,r,o in S[256.0][:12]:
    q=pre(P,r); A0,A1=q['A0'],q['A1']
    R=F(o[2]); s=2*R+2*F(r); qinf=(s*s-4*F(r)**2)/4
    row=[]
    for k in range(3):
        x,y=P[k]
        v=((A0*(A0-2.0*x)+A1*(A1-2.0*y))+q['n'][k])-r*r
        ex=(F(A0)-F(x))**2+(F(A1)-F(y))**2-F(r)**2
        row.append('%+.3f/%+.3f'%(float((F(v)-qinf)/F(U)),float((ex-qinf)/F(U))))
    print(row, root(-1.0,-2.0*r,v)==o[2])
