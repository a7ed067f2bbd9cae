"""vector file A: shift-model success split by line orientation, Q and sign pattern of t"""
import collections, math
import model9
L=[l.split() for l in open('/work/main/reference_data/esys/findings/fillin/fillinwp2d_vectors.txt') if not l.startswith('#')]
st=collections.Counter()
for t in L:
    v=[float.fromhex(x) for x in t[1:]]
    if not int(v[14]) or t[0]!='A': continue
    p1,p2,Q,D,r1,r2,c,r=(v[0:2],v[3:5],v[6:8],v[9:11],v[12],v[13],v[15:17],v[18])
    o=model9.wp2(p1,p2,Q,D,r1,r2,1,1)
    okk= o is not None and o[1]==r and o[0][0]==c[0] and o[0][1]==c[1]
    k='D=%s Q=%s'%(D,Q)
    st[k+' n']+=1; st[k+' ok']+=okk
for k in sorted(st): print(k, st[k])
