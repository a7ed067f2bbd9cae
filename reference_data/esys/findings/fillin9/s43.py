"""X line class a: error sizes of library vs transplant (x in ulp(1), r in ulp(1)), both D"""
import pickle, collections, math, statistics, sys
sys.path.insert(0,'../fillin8')
from cand import wp2
from fractions import Fraction as F
D = pickle.load(open('/tmp/f9/yex.pkl','rb'))
E=collections.defaultdict(list)
for (cl,yc), L in D.items():
    if cl!='a': continue
    for c, res in L:
        u1, v1, u2, v2, r1, r2, X, R, o = c
        cc=wp2([u1,v1],[u2,v2],[0.0,0.0],[1.0,0.0],r1,r2,0,2)
        for sg in (1.0,-1.0):
            ol=res['X',sg]
            if not ol[0] or cc is None: continue
            E['lib x'].append(abs(ol[1][0]-X)*2**52); E['lib r'].append(abs(ol[2]-R)*2**52)
            E['T x'].append(abs(cc[0][0]-X)*2**52); E['T r'].append(abs(cc[1]-R)*2**52)
            E['lib x - T x'].append(abs(ol[1][0]-cc[0][0])*2**52)
for k,v in E.items():
    v=sorted(v); print(k, 'median %.2f  p90 %.2f  max %.3g  zero %d/%d'%(v[len(v)//2], v[int(len(v)*0.9)], v[-1], sum(1 for t in v if t==0), len(v)))
