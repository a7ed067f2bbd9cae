import pickle, math, itertools
from eqq import pre, root
cs=pickle.load(open('pyth.pkl','rb'))
eqT=pickle.load(open('eqT.pkl','rb'))
def cands(P,r,q,k):
    x,y=P[k]; D=q['det']; Nx,Ny=q['Nx'],q['Ny']; n=q['n'][k]; A0,A1=q['A0'],q['A1']
    DD=D*D; rr=r*r
    out={}
    ux=Nx-2.0*D*x; uy=Ny-2.0*D*y
    out['F1']=(Nx*ux+Ny*uy)/DD+n-rr
    out['F1b']=(Nx*ux+Ny*uy)/DD+(n-rr)
    out['F2']=(Nx*ux)/DD+(Ny*uy)/DD+n-rr
    out['F3']=(Nx*ux)/D/D+(Ny*uy)/D/D+n-rr
    out['F4']=(Nx*ux+Ny*uy)/D/D+n-rr
    out['F5']=A0*(ux/D)+A1*(uy/D)+n-rr
    out['F6']=(Nx/D)*(ux/D)+(Ny/D)*(uy/D)+n-rr
    out['F7']=(Nx*(ux/D)+Ny*(uy/D))/D+n-rr
    out['F8']=((Nx*Nx-2.0*D*x*Nx)+(Ny*Ny-2.0*D*y*Ny))/DD+n-rr
    out['F9']=(Nx*Nx+Ny*Ny-2.0*D*(x*Nx+y*Ny))/DD+n-rr
    out['F10']=A0*(A0-2.0*x)+A1*(A1-2.0*y)+n-rr
    out['F11']=(Nx*ux)/DD+((Ny*uy)/DD+n)-rr
    return {kk:root(-1.0,-2.0*r,v) for kk,v in out.items()}
res={}
cp=pickle.load(open('cp.pkl','rb'))
for name,S in (('cp16',cp[16.0]),('cp256',cp[256.0]),('pyth',cs),('T0',eqT[0.0]),('T16',eqT[16.0]),('T256',eqT[256.0])):
    for P,r,o in S:
        q=pre(P,r)
        for k in range(3):
            for nm,R in cands(P,r,q,k).items():
                res.setdefault((nm,k),{}).setdefault(name,0)
                res[(nm,k)][name]+=R==o[2]
for k,v in sorted(res.items()): print(k,v)
