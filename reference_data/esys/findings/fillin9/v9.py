"""score model9 on fillin/fillinwp2d_vectors.txt (decision, r bits, centre bits) per kind, cmode 0/1, disc 1/2"""
import collections, sys
from model9 import wp2
L=[l.split() for l in open('/work/main/reference_data/esys/findings/fillin/fillinwp2d_vectors.txt') if not l.startswith('#')]
st=collections.Counter()
for t in L:
    kind=t[0]; v=[float.fromhex(x) for x in t[1:]]
    p1=v[0:2]; p2=v[3:5]; Q=v[6:8]; D=v[9:11]; r1=v[12]; r2=v[13]; ok=int(v[14]); c=v[15:17]; r=v[18]
    for cm in (0,1):
        for qd in (1,2):
            o=wp2(p1,p2,Q,D,r1,r2,cm,qd)
            k='%s c%d d%d '%(kind,cm,qd)
            st[k+'n']+=1; st[k+'dec']+= (o is not None)==bool(ok)
            if ok and o: st[k+'both']+=1; st[k+'r']+= o[1]==r; st[k+'all']+= o[1]==r and o[0][0]==c[0] and o[0][1]==c[1]
for k in sorted(st): print(k, st[k])
