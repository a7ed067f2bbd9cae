"""vector file A kinds failing with c = 2(|t1|+|t2|): which c = k*base (k in 0..8 step 1/4) works?"""
import collections, math
import model9
L=[l.split() for l in open('/work/main/reference_data/esys/findings/fillin/fillinwp2d_vectors.txt') if not l.startswith('#')]
st=collections.Counter(); n=0
for t in L:
    v=[float.fromhex(x) for x in t[1:]]
    if not int(v[14]): continue
    kind,p1,p2,Q,D,r1,r2,c,r=(t[0],v[0:2],v[3:5],v[6:8],v[9:11],v[12],v[13],v[15:17],v[18])
    Lh=math.sqrt(D[0]*D[0]+D[1]*D[1]); Dh=[D[0]/Lh,D[1]/Lh]
    t1=(p1[0]-Q[0])*Dh[0]+(p1[1]-Q[1])*Dh[1]; t2=(p2[0]-Q[0])*Dh[0]+(p2[1]-Q[1])*Dh[1]
    def ok(cc, qd=1):
        O=[Q[0]-cc*Dh[0],Q[1]-cc*Dh[1]]
        o=model9.wp2(p1,p2,O,D,r1,r2,0,qd)
        return o is not None and o[1]==r and o[0][0]==c[0] and o[0][1]==c[1]
    if kind!='A': continue
    if ok(2*(abs(t1)+abs(t2))): st['base ok']+=1; continue
    hits=[]
    for bn,b in (('|t1|+|t2|',abs(t1)+abs(t2)),('|t1|',abs(t1)),('|t2|',abs(t2)),('|t1-t2|',abs(t1-t2)),('|t1+t2|',abs(t1+t2))):
        for k in range(0,33):
            if ok(k/4*b): hits.append('%g*%s'%(k/4,bn))
    for qd in (2,):
        if ok(2*(abs(t1)+abs(t2)),2): hits.append('disc2')
    st['fail']+=1; st['fail, some hit']+=bool(hits)
    if n<30: print('t1 %+.3f t2 %+.3f D %s Q %s :'%(t1,t2,[round(x,2) for x in D],[round(x,2) for x in Q]), hits[:8]); n+=1
print(st)
