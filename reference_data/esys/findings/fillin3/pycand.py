import pickle, math, itertools
from eqq import pre, root
cs=pickle.load(open('pyth.pkl','rb'))
eqT=pickle.load(open('eqT.pkl','rb'))
def cands(P,r,q,k):
    x,y=P[k]; D=q['det']; Nx,Ny=q['Nx'],q['Ny']; n=q['n'][k]; A0,A1=q['A0'],q['A1']
    iD=1.0/D; B0,B1=Nx*iD,Ny*iD
    out={}
    out['S1']=root(-(D*D),-2.0*r*(D*D),(Nx*Nx+Ny*Ny)-2.0*D*(x*Nx+y*Ny)+D*D*(n-r*r))
    out['S1b']=root(-(D*D),-2.0*r*(D*D),((Nx*Nx+Ny*Ny)-2.0*D*(x*Nx+y*Ny))+(D*D)*n-(D*D)*(r*r))
    out['S2']=root(-1.0,-2.0*r,(Nx*Nx+Ny*Ny)/(D*D)-2.0*(x*Nx+y*Ny)/D+(n-r*r))
    out['S3']=root(-1.0,-2.0*r,(B0*B0+B1*B1)-2.0*(x*B0+y*B1)+(n-r*r))
    out['S3f']=root(-1.0,-2.0*r,((B0*(B0-2*x)+B1*(B1-2*y))+n)-r*r)
    out['S4']=root(-1.0,-2.0*r,(A0*A0+A1*A1)-2.0*(x*A0+y*A1)+(n-r*r))
    return out
res={}
for name,S in (('pyth',cs),('T0',eqT[0.0]),('T16',eqT[16.0]),('T256',eqT[256.0])):
    for P,r,o in S:
        q=pre(P,r)
        for k in range(3):
            for nm,R in cands(P,r,q,k).items():
                res.setdefault((nm,k),{}).setdefault(name,0)
                res[(nm,k)][name]+=R==o[2]
for k,v in sorted(res.items()): print(k,v)
