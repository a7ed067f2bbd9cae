import pickle, collections, math
from yc import ycand
D = pickle.load(open('/tmp/f9/yex.pkl','rb'))
st = collections.Counter()
for (cl,yc), L in D.items():
    for c, res in L:
        u1, v1, u2, v2, r1, r2, X, R, o = c
        for sg in (1.0,-1.0):
            ol = res['Y',sg]
            if not ol[0]: continue
            for qaf in (0,1):
              for disc in (1,2):
                cc = ycand((v1,u1),(v2,u2),r1,r2,sg,qaf=qaf,disc=disc)
                k = '%s qa%d d%d sg%d'%(yc,qaf,disc,sg)
                st[k+' n']+=1
                if cc: st[k+' x']+= cc[0]==ol[1][0]; st[k+' y']+= cc[1]==ol[1][1]
for k in sorted(st): print(k, st[k])
