"""X line: does lib x equal the transplant x? and lib r vs transplant r, per class, D+ and D-"""
import sys, pickle, collections, math; sys.path.insert(0,'../fillin8')
from cand import wp2
D = pickle.load(open('/tmp/f9/yex.pkl','rb'))
st=collections.Counter()
for (cl,yc), L in D.items():
    for c, res in L[:1500]:
        u1, v1, u2, v2, r1, r2, X, R, o = c
        for sg in (1.0,-1.0):
            ol=res['X',sg]
            if not ol[0]: continue
            for q in (1,2):
                cc=wp2([u1,v1],[u2,v2],[0.0,0.0],[sg,0.0],r1,r2,0,q)
                k='%s d%d X%+d '%(cl,q,sg); st[k+'n']+=1
                if cc: st[k+'x']+= cc[0][0]==ol[1][0]; st[k+'r']+= cc[1]==ol[2]
for k in sorted(st): print(k, st[k])
