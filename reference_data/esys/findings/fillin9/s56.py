"""X line du=0: origin O = -sigma*c*e_x with c = k*|u1|; score over all 300 cases, both D"""
import sys, pickle, math, collections; sys.path.insert(0,'../fillin')
from oracle import fillinwp2
from s54 import T1
cases = pickle.load(open('/tmp/f7/du0u.pkl','rb'))
st=collections.Counter(); N=0
for cs in cases:
    u1, v1, u2, v2, r1, r2, o, o0 = cs
    libs={sg: fillinwp2([u1,v1,0],[u2,v2,0],[0,0,0],[sg,0,0],r1,r2)[1][0] for sg in (1.0,-1.0)}
    N+=2
    for kf in (0,1,2,3,4,5,6,8):
        for sg in (1.0,-1.0):
            O=-sg*kf*abs(u1); b=T1(u1-O,v1,u2-O,v2,r1,r2)
            st['c=%d|u1|'%kf]+= b is not None and O+b[0]==libs[sg]
for k in sorted(st): print(k, st[k], '/', N)
