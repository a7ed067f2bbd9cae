# the bit-exact 2D FillIn for equal radii (fillin3.md section 1): r and centre against the oracle sets
import pickle, math
from eqq import pre, root
def fillin2_eq(P,r):
    q=pre(P,r); (x3,y3)=P[2]; D=q['det']; Nx,Ny=q['Nx'],q['Ny']
    qc=(Nx*Nx+Ny*Ny)/(D*D)+(q['n'][2]-2.0*(x3*Nx+y3*Ny)/D)-r*r
    return root(-1.0,-2.0*r,qc),(Nx/D,Ny/D)
for name,S in (('eqT',pickle.load(open('eqT.pkl','rb'))),('cp',pickle.load(open('cp.pkl','rb')))):
    for T,cs in S.items():
        ok=sum(fillin2_eq(P,r)==(o[2],tuple(o[1][:2])) for P,r,o in cs)
        print(name,T,ok,len(cs))
cs=pickle.load(open('pyth.pkl','rb'))
print('pyth',sum(fillin2_eq(P,r)==(o[2],tuple(o[1][:2])) for P,r,o in cs),len(cs))
