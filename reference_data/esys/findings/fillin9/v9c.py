"""vector file: vary the shift length c (O = Q - c*Dhat), disc-1 transplant relative to O; r and centre bits"""
import collections, math
import model9
L=[l.split() for l in open('/work/main/reference_data/esys/findings/fillin/fillinwp2d_vectors.txt') if not l.startswith('#')]
data=[]
for t in L:
    v=[float.fromhex(x) for x in t[1:]]
    if int(v[14]): data.append((t[0],v[0:2],v[3:5],v[6:8],v[9:11],v[12],v[13],v[15:17],v[18]))
def run(cf):
    st=collections.Counter()
    for kind,p1,p2,Q,D,r1,r2,c,r in data:
        Lh=math.sqrt(D[0]*D[0]+D[1]*D[1]); Dh=[D[0]/Lh,D[1]/Lh]
        t1=(p1[0]-Q[0])*Dh[0]+(p1[1]-Q[1])*Dh[1]; t2=(p2[0]-Q[0])*Dh[0]+(p2[1]-Q[1])*Dh[1]
        s1=abs(-Dh[1]*(p1[0]-Q[0])+Dh[0]*(p1[1]-Q[1])); s2=abs(-Dh[1]*(p2[0]-Q[0])+Dh[0]*(p2[1]-Q[1]))
        cc=cf(t1,t2,s1,s2,r1,r2)
        O=[Q[0]-cc*Dh[0],Q[1]-cc*Dh[1]]
        o=model9.wp2(p1,p2,O,D,r1,r2,0,1)
        st[kind]+= o is not None and o[1]==r and o[0][0]==c[0] and o[0][1]==c[1]
    return st
cfs={'2(|t1|+|t2|)':lambda t1,t2,s1,s2,r1,r2:2*(abs(t1)+abs(t2)),
     '1.5(..)':lambda t1,t2,s1,s2,r1,r2:1.5*(abs(t1)+abs(t2)),
     '3(..)':lambda t1,t2,s1,s2,r1,r2:3*(abs(t1)+abs(t2)),
     '4(..)':lambda t1,t2,s1,s2,r1,r2:4*(abs(t1)+abs(t2)),
     '2(..)+|t1-t2|':lambda t1,t2,s1,s2,r1,r2:2*(abs(t1)+abs(t2))+abs(t1-t2),
     '2(..)+(s1+s2)':lambda t1,t2,s1,s2,r1,r2:2*(abs(t1)+abs(t2))+(s1+s2),
     '2(..)+(r1+r2)':lambda t1,t2,s1,s2,r1,r2:2*(abs(t1)+abs(t2))+(r1+r2),
     '2(|P1|+|P2|)':lambda t1,t2,s1,s2,r1,r2:2*(math.hypot(t1,s1)+math.hypot(t2,s2)),
     '|t1|+|t2|+|t1+t2|':lambda t1,t2,s1,s2,r1,r2:abs(t1)+abs(t2)+abs(t1+t2),
     '4max':lambda t1,t2,s1,s2,r1,r2:4*max(abs(t1),abs(t2)),
     '2(|t1|+|t2|)+2|t1-t2|':lambda t1,t2,s1,s2,r1,r2:2*(abs(t1)+abs(t2))+2*abs(t1-t2),
     '0':lambda *a:0.0}
for nm,f in cfs.items(): print(nm, dict(run(f)))
print('--- signed')
cfs2={'2(t1+t2)':lambda t1,t2,s1,s2,r1,r2:2*(t1+t2),'-2(t1+t2)':lambda t1,t2,s1,s2,r1,r2:-2*(t1+t2),
      '2(|t1|+|t2|) ':lambda t1,t2,s1,s2,r1,r2:2*(abs(t1)+abs(t2)),'-2(|t1|+|t2|)':lambda t1,t2,s1,s2,r1,r2:-2*(abs(t1)+abs(t2))}
for nm,f in cfs2.items(): print(nm, dict(run(f)))
