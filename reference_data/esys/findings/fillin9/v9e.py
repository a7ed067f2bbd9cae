"""vector file A: is the shift only an output re-basing? compare full shift vs unshifted + rebased output"""
import collections, math
import model9
L=[l.split() for l in open('/work/main/reference_data/esys/findings/fillin/fillinwp2d_vectors.txt') if not l.startswith('#')]
st=collections.Counter()
for t in L:
    v=[float.fromhex(x) for x in t[1:]]
    if not int(v[14]) or t[0]!='A': continue
    p1,p2,Q,D,r1,r2,c,r=(v[0:2],v[3:5],v[6:8],v[9:11],v[12],v[13],v[15:17],v[18])
    Dh=D
    t1=(p1[0]-Q[0])*Dh[0]+(p1[1]-Q[1])*Dh[1]; t2=(p2[0]-Q[0])*Dh[0]+(p2[1]-Q[1])*Dh[1]
    cc=2*(abs(t1)+abs(t2)); O=[Q[0]-cc*Dh[0],Q[1]-cc*Dh[1]]
    full=model9.wp2(p1,p2,O,D,r1,r2,0,1)
    T=model9.wp2(p1,p2,Q,D,r1,r2,0,1)
    if T is None or full is None: continue
    # rebase: along coordinate of the output expressed relative to O then added back
    Mx=[O[0]+(T[0][0]-O[0]), O[1]+(T[0][1]-O[1])]
    st['n']+=1
    st['full all']+= full[1]==r and full[0][0]==c[0] and full[0][1]==c[1]
    st['rebase all']+= T[1]==r and Mx[0]==c[0] and Mx[1]==c[1]
    st['full r']+= full[1]==r; st['T r']+= T[1]==r
    ax = 0 if D[0]!=0 else 1
    st['full along']+= full[0][ax]==c[ax]; st['full normal']+= full[0][1-ax]==c[1-ax]
    st['rebase along']+= Mx[ax]==c[ax]
print(st)
