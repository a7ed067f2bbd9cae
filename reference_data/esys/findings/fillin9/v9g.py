"""vector A failing cases: feasible c (fine grid, relative to c0 = 2(|t1|+|t2|)) """
import collections, math
import model9
L=[l.split() for l in open('/work/main/reference_data/esys/findings/fillin/fillinwp2d_vectors.txt') if not l.startswith('#')]
n=0
for t in L:
    v=[float.fromhex(x) for x in t[1:]]
    if not int(v[14]) or t[0]!='A': continue
    p1,p2,Q,D,r1,r2,c,r=(v[0:2],v[3:5],v[6:8],v[9:11],v[12],v[13],v[15:17],v[18])
    t1=(p1[0]-Q[0])*D[0]+(p1[1]-Q[1])*D[1]; t2=(p2[0]-Q[0])*D[0]+(p2[1]-Q[1])*D[1]
    c0=2*(abs(t1)+abs(t2))
    def ok(cc):
        O=[Q[0]-cc*D[0],Q[1]-cc*D[1]]
        o=model9.wp2(p1,p2,O,D,r1,r2,0,1)
        return o is not None and o[1]==r and o[0][0]==c[0] and o[0][1]==c[1]
    if ok(c0): continue
    fe=[k/100 for k in range(0,1201) if ok(k/100*c0/4)]   # c from 0 to 3*c0
    # intervals
    iv=[]; 
    for f in fe:
        if iv and abs(f-iv[-1][1])<0.011: iv[-1][1]=f
        else: iv.append([f,f])
    print('t1 %+.3f t2 %+.3f c0 %.3f  feasible c/c0*4:'%(t1,t2,c0), [(a,b) for a,b in iv][:6])
    n+=1
    if n>14: break
