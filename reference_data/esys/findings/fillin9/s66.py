"""with bf=2: vary the shift c (k*(|t1|+|t2|)), and the quadratic disc"""
import collections, itertools, math
exec(open('s64.py').read().split('res=[]')[0])
import model9b
def wpc(p1,p2,Q,Dv,r1,r2,k,qd):
    L_=math.hypot(Dv[0],Dv[1]); Dh=[Dv[0]/L_,Dv[1]/L_]
    t1=(p1[0]-Q[0])*Dh[0]+(p1[1]-Q[1])*Dh[1]; t2=(p2[0]-Q[0])*Dh[0]+(p2[1]-Q[1])*Dh[1]
    # emulate shift k*(|t1|+|t2|) by moving Q: model shifts by 2(|t1|+|t2|) itself, so call with cmode=0 and O built here
    c=k*(abs(t1)+abs(t2)); O=[Q[0]-c*Dh[0],Q[1]-c*Dh[1]]
    o=model9b.wp2(p1,p2,O,Dv,r1,r2,2,0,0,qd,0)
    return o
for k,qd in itertools.product((0,1,1.5,2,2.5,3,4),(1,2)):
    st=collections.Counter()
    for kind,p1,p2,Q,Dv,r1,r2,c,r in vec+ex:
        o=wpc(p1,p2,Q,Dv,r1,r2,k,qd)
        st[kind]+= o is not None and o[1]==r and o[0][0]==c[0] and o[0][1]==c[1]
    print(k,qd,dict(st))
