"""Y line: quadratic on disc 1 or 2 chosen by a D-odd rule?"""
import pickle, collections, math
from yc import ycand
D = pickle.load(open('/tmp/f9/yex.pkl','rb'))
st=collections.Counter()
for (cl,yc), L in D.items():
    if yc=='pq': continue
    for c, res in L[:3000]:
        u1, v1, u2, v2, r1, r2, X, R, o = c
        x1 = ycand((v1,u1),(v2,u2),r1,r2,1.0,disc=1); x2 = ycand((v1,u1),(v2,u2),r1,r2,1.0,disc=2)
        x1 = x1 and x1[0]; x2 = x2 and x2[0]
        for sg in (1.0,-1.0):
            ol=res['Y',sg]
            if not ol[0]: continue
            xl=ol[1][0]; k=yc+' '; st[k+'n']+=1
            st[k+'d1']+=x1==xl; st[k+'d2']+=x2==xl; st[k+'either']+= xl in (x1,x2)
            du=u2-u1
            pick = x2 if sg*du>0 else x1
            st[k+'pick sg*du>0 -> d2']+= pick==xl
            pick = x1 if sg*du>0 else x2
            st[k+'pick sg*du>0 -> d1']+= pick==xl
            st[k+'x1==x2']+= x1==x2
for k in sorted(st): print(k, st[k])
