# the quadratic's centre computed differently from the output centre?
import pickle, math, sys
sys.path.insert(0,'../fillin2')
from trees import trees, evalall, show
from eqq import pre, root
cp=pickle.load(open('cp.pkl','rb')); eqT=pickle.load(open('eqT.pkl','rb'))
def centres(P,q):
    D=q['det']; Nx,Ny=q['Nx'],q['Ny']; iD=1.0/D
    ax,ay,cx,cy,e,f=q['ax'],q['ay'],q['cx'],q['cy'],q['e'],q['f']
    out={'out':(q['A0'],q['A1']),'inv':(Nx*iD,Ny*iD)}
    # Gauss, eliminate x with row1
    m=cx/ax; yy=(f-m*e)/(cy-m*ay); xx=(e-ay*yy)/ax; out['gx']=(xx,yy)
    m=cy/ay; xx=(f-m*e)/(cx-m*ax); yy=(e-ax*xx)/ay; out['gy']=(xx,yy)
    out['inv2']=(e*(cy*iD)-f*(ay*iD), f*(ax*iD)-e*(cx*iD))
    out['inv3']=((e*cy)*iD-(ay*f)*iD,(ax*f)*iD-(e*cx)*iD)
    return out
res={}
for name,S in (('cp256',cp[256.0]),('T256',eqT[256.0]),('T0',eqT[0.0])):
    for P,r,o in S:
        q=pre(P,r)
        for cn,(A0,A1) in centres(P,q).items():
            for k in range(3):
                x,y=P[k]
                vals=[A0*A0,A1*A1,-2.0*x*A0,-2.0*y*A1,q['n'][k],-r*r]
                V=evalall(range(6),vals)
                c=res.setdefault((cn,k,name),[0]*len(V))
                for i,v in enumerate(V): c[i]+=root(-1.0,-2.0*r,v)==o[2]
TR=trees(range(6)); names=['A0^2','A1^2','-2xA0','-2yA1','n','-r2']
for key,c in sorted(res.items()):
    i=max(range(len(c)),key=lambda i:c[i]); print(key,c[i],show(TR[i],names))
