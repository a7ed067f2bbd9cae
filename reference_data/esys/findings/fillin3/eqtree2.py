# equal radii: trees over several leaf systems, scored on T=16 and T=256 sets
import pickle, math, sys
sys.path.insert(0,'../fillin2')
from trees import trees, evalall, show
from eqq import S, pre, root
def systems(q,P,r,k):
    x,y=P[k]; A0,A1=q['A0'],q['A1']
    return {
     'S3':(['x(x-2A0)','y(y-2A1)','A0^2','A1^2','-r2'],[x*(x-2.0*A0),y*(y-2.0*A1),A0*A0,A1*A1,-(r*r)]),
     'S3b':(['x(x-2A0)','y(y-2A1)','A0^2','A1^2','-r2'],[x*(x-2.0*A0),y*(y-2.0*A1),A0*A0,A1*A1,-(r*r)]),
     'S4':(['A0(A0-2x)','y(y-2A1)','x2','A1^2','-r2'],[A0*(A0-2.0*x),y*(y-2.0*A1),x*x,A1*A1,-(r*r)]),
     'S5':(['A0(A0-2x)','A1(A1-2y)','x2','y2','-r2'],[(A0-x-x)*A0,(A1-y-y)*A1,x*x,y*y,-(r*r)]),
     'S6':(['A0^2','A1^2','-2xA0','-2yA1','n-r2'],[A0*A0,A1*A1,-2.0*x*A0,-2.0*y*A1,q['n'][k]-r*r]),
     'S7':(['A0^2','A1^2','-2xA0','-2yA1','n','-r2'],[A0*A0,A1*A1,-2.0*x*A0,-2.0*y*A1,q['n'][k],-r*r]),
    }
res={}
for T in (16.0,256.0):
    for P,r,o in S[T][:150]:
        q=pre(P,r)
        for k in range(3):
            for nm,(names,vals) in systems(q,P,r,k).items():
                V=evalall(range(len(vals)),vals)
                c=res.setdefault((nm,k),[0]*len(V))
                for i,v in enumerate(V): c[i]+=root(-1.0,-2.0*r,v)==o[2]
for (nm,k),c in sorted(res.items()):
    names=systems(pre(S[0.0][0][0],0.1),S[0.0][0][0],0.1,k)[nm][0]
    TR=trees(range(len(names)))
    best=sorted(range(len(c)),key=lambda i:-c[i])[:2]
    print(nm,k,[(show(TR[i],names),c[i]) for i in best])
