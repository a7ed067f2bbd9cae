"""Y line: transplant relative to O = Q - sigma*c*Dhat, c = k(|u1|+|u2|), disc 1/2: score x and y"""
import pickle, collections, math
from yc import ycand
D = pickle.load(open('/tmp/f9/yex.pkl','rb'))
st=collections.Counter()
for (cl,yc), L in D.items():
    if yc=='pq': continue
    for c, res in L[:700]:
        u1, v1, u2, v2, r1, r2, X, R, o = c
        for sg in (1.0,-1.0):
            ol=res['Y',sg]
            if not ol[0]: continue
            st[yc+' n']+=1
            for kf in (0,2,4):
                cv=kf*(abs(u1)+abs(u2))/2 if kf!=4 else 2*(abs(u1)+abs(u2))
                cv = {0:0.0, 2:(abs(u1)+abs(u2)), 4:2*(abs(u1)+abs(u2))}[kf]
                for disc in (1,2):
                    oy=-sg*cv
                    cc=ycand((v1,u1-oy),(v2,u2-oy),r1,r2,1.0,disc=disc)
                    if cc is None: continue
                    k='%s c=%d(|u1|+|u2|)/2 d%d'%(yc,kf,disc)
                    st[k+' x']+= cc[0]==ol[1][0]; st[k+' y']+= oy+cc[1]==ol[1][1]
                    st[k+' both']+= cc[0]==ol[1][0] and oy+cc[1]==ol[1][1]
for k in sorted(st): print(k, st[k])
