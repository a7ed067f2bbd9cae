# family around S2: |N|^2/det^2 - 2 p.N/det + n, then - r^2 (Cramer numerators, divisions late)
import pickle, math
from eqq import pre, root
cs=pickle.load(open('pyth.pkl','rb')); cp=pickle.load(open('cp.pkl','rb')); eqT=pickle.load(open('eqT.pkl','rb'))
def fam(P,r,q,k):
    x,y=P[k]; D=q['det']; Nx,Ny=q['Nx'],q['Ny']; n=q['n'][k]; rr=r*r; DD=D*D
    o={}
    o['a']=(Nx*Nx+Ny*Ny)/DD-2.0*(x*Nx+y*Ny)/D+n-rr
    o['b']=((Nx*Nx+Ny*Ny)/DD-2.0*(x*Nx+y*Ny)/D)+(n-rr)
    o['c']=(Nx*Nx+Ny*Ny)/DD+(n-2.0*(x*Nx+y*Ny)/D)-rr
    o['d']=((Nx*Nx+Ny*Ny)/D-2.0*(x*Nx+y*Ny))/D+n-rr
    o['e']=(Nx*Nx+Ny*Ny)/D/D-2.0*(x*Nx+y*Ny)/D+n-rr
    o['f']=(Nx*Nx/DD+Ny*Ny/DD)-2.0*(x*Nx/D+y*Ny/D)+n-rr
    o['g']=(Nx*(Nx-2.0*x*D)+Ny*(Ny-2.0*y*D))/DD+n-rr
    o['h']=((Nx*Nx+Ny*Ny)-2.0*D*(x*Nx+y*Ny))/DD+n-rr
    return {kk:root(-1.0,-2.0*r,v) for kk,v in o.items()}
res={}
for name,S in (('pyth',cs),('cp256',cp[256.0]),('T256',eqT[256.0]),('T16',eqT[16.0]),('T0',eqT[0.0])):
    for P,r,o in S:
        q=pre(P,r)
        for k in range(3):
            for nm,R in fam(P,r,q,k).items():
                d=res.setdefault((nm,k),{}); d[name]=d.get(name,0)+(R==o[2])
for k,v in sorted(res.items()): print(k,v)
