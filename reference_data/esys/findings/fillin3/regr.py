# regression of the library's qc error on the rounding errors of candidate first-level operations
import pickle, math, numpy as np
from fractions import Fraction as F
from eqq import pre
cp=pickle.load(open('cp.pkl','rb'))
T=256.0
U=math.ulp(65536.0)
def rnd(exact):  # rounding error of a float op: fl(v)-v, given exact Fraction
    return float(F(float(exact))-exact)
rows=[];ys=[];names=None
for P,r,o in cp[T]:
    q=pre(P,r); A0,A1=F(q['A0']),F(q['A1'])
    p=[(F(a),F(b)) for a,b in P]
    R=F(o[2]); s=2*R+2*F(r); qinf=(s*s-4*F(r)**2)/4
    x,y=p[0]
    ex=(A0-x)**2+(A1-y)**2-F(r)**2
    ys.append(float((qinf-ex)/U))
    f={}
    f['A0A0']=rnd(A0*A0); f['A1A1']=rnd(A1*A1)
    for k in range(3):
        x,y=p[k]
        f['A0x%d'%k]=rnd(A0*x); f['A1y%d'%k]=rnd(A1*y)
        f['L0_%d'%k]=rnd(A0*(A0-2*x)); f['L1_%d'%k]=rnd(A1*(A1-2*y))
    D=F(q['det']); Nx,Ny=F(q['Nx']),F(q['Ny'])
    f['NxNx/DD']=rnd(Nx*Nx)/float(D*D); f['NyNy/DD']=rnd(Ny*Ny)/float(D*D)
    f['A0exact']=float(2*(A0-p[0][0])*(Nx/D-A0)); f['A1exact']=float(2*(A1-p[0][1])*(Ny/D-A1))
    names=list(f); rows.append([f[k]/U for k in names])
X=np.array(rows); Y=np.array(ys)
print('err/U sample',np.round(Y[:20],3))
print('std Y',Y.std())
# greedy forward selection
sel=[]
for it in range(6):
    best=None
    for j in range(len(names)):
        if j in sel: continue
        S=sel+[j]; c,res,_,_=np.linalg.lstsq(X[:,S],Y,rcond=None)
        rr=((X[:,S]@c-Y)**2).mean()
        if best is None or rr<best[0]: best=(rr,j,c)
    sel.append(best[1]); print([names[j] for j in sel],np.round(best[2],3),'rms',math.sqrt(best[0]))
