# per case: does ANY summation tree of a leaf set give the library's r?
import pickle, math, sys
sys.path.insert(0,'../fillin2')
from trees import trees, evalall, show
from eqq import pre, root
cp=pickle.load(open('cp.pkl','rb'))
def leafsets(P,r,q,k):
    x,y=P[k]; A0,A1=q['A0'],q['A1']
    return {'7':[A0*A0,A1*A1,-2.0*x*A0,-2.0*y*A1,x*x,y*y,-r*r],
            'fac':[A0*(A0-2.0*x),A1*(A1-2.0*y),x*x,y*y,-r*r],
            'fac2':[x*(x-2.0*A0),y*(y-2.0*A1),A0*A0,A1*A1,-r*r]}
cnt={}
for P,r,o in cp[256.0][:60]:
    q=pre(P,r)
    for k in range(3):
        for nm,vals in leafsets(P,r,q,k).items():
            V=evalall(range(len(vals)),vals)
            hit=any(root(-1.0,-2.0*r,v)==o[2] for v in V)
            cnt.setdefault((nm,k),0); cnt[(nm,k)]+=hit
print(cnt)
