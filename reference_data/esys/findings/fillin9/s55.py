"""X line du=0 u!=0: per case, which c in [0,8] (O = -sigma*c) reproduces lib for both D signs"""
import sys, pickle, math; sys.path.insert(0,'../fillin')
from oracle import fillinwp2
from s54 import T1
cases = pickle.load(open('/tmp/f7/du0u.pkl','rb'))
grid=[k/32 for k in range(0,257)]
for cs in cases[:24]:
    u1, v1, u2, v2, r1, r2, o, o0 = cs
    libs={sg: fillinwp2([u1,v1,0],[u2,v2,0],[0,0,0],[sg,0,0],r1,r2)[1][0] for sg in (1.0,-1.0)}
    good=[]
    for c in grid:
        okb=True
        for sg in (1.0,-1.0):
            O=-sg*c; b=T1(u1-O,v1,u2-O,v2,r1,r2)
            if b is None or O+b[0]!=libs[sg]: okb=False; break
        good.append(okb)
    # compress to intervals
    iv=[]; start=None
    for i,gd in enumerate(good):
        if gd and start is None: start=grid[i]
        if not gd and start is not None: iv.append((start,grid[i-1])); start=None
    if start is not None: iv.append((start,grid[-1]))
    print('u1 %+.3f v1 %.3f v2 %.3f r1 %.3f r2 %.3f x %+.3f :'%(u1,v1,v2,r1,r2,o[1]), iv[:6])
