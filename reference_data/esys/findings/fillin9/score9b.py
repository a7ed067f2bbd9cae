"""tallies for final9 on the vector file, exact-answer sets (both lines, both D), du=0 sets, random 2^-8 grid sets"""
import collections, pickle, sys, random
sys.path.insert(0,'../fillin')
from oracle import fillinwp2
from final9 import fillinwp2d as wp
st=collections.Counter()
def eq(m,ok,c,r): return m is not None and m[1]==r and m[0][0]==c[0] and m[0][1]==c[1]
L=[l.split() for l in open('/work/main/reference_data/esys/findings/fillin/fillinwp2d_vectors.txt') if not l.startswith('#')]
for t in L:
    v=[float.fromhex(x) for x in t[1:]]
    p1,p2,Q,D,r1,r2,ok,c,r=(v[0:2],v[3:5],v[6:8],v[9:11],v[12],v[13],int(v[14]),v[15:17],v[18])
    m=wp(p1,p2,Q,D,r1,r2); k='vec %s '%t[0]
    st[k+'n']+=1; st[k+'decision']+=(m is not None)==bool(ok)
    if ok: st[k+'fits']+=1; st[k+'r bit']+= m is not None and m[1]==r; st[k+'all bit']+=eq(m,ok,c,r)
D=pickle.load(open('/tmp/f9/yex.pkl','rb'))
for (cl,yc),Lc in D.items():
    for cse,res in Lc:
        u1,v1,u2,v2,r1,r2,X,R,o=cse
        for ln in 'XY':
            for sg in (1.0,-1.0):
                ol=res[ln,sg]
                if ln=='X': p1=[u1,v1];p2=[u2,v2];Dv=[sg,0.0]; cls=cl
                else: p1=[v1,u1];p2=[v2,u2];Dv=[0.0,sg]; cls=yc
                m=wp(p1,p2,[0.0,0.0],Dv,r1,r2); k='ex %s-line '%ln
                st[k+'n']+=1; st[k+'decision']+=(m is not None)==ol[0]
                if ol[0]: st[k+'fits']+=1; st[k+'all bit']+=eq(m,1,ol[1],ol[2])
for fn in ('du0u0','du0u'):
    for cs in pickle.load(open('/tmp/f7/%s.pkl'%fn,'rb')):
        u1,v1,u2,v2,r1,r2=cs[:6]
        for sg in (1.0,-1.0):
            ol=fillinwp2([u1,v1,0],[u2,v2,0],[0,0,0],[sg,0,0],r1,r2)
            m=wp([u1,v1],[u2,v2],[0.0,0.0],[sg,0.0],r1,r2); k='%s '%fn
            st[k+'n']+=1; st[k+'decision']+=(m is not None)==ol[0]
            if ol[0]: st[k+'fits']+=1; st[k+'all bit']+=eq(m,1,ol[1],ol[2])
random.seed(9)
def g(a,b,k=256): return round(random.uniform(a,b)*k)/k
for it in range(1500):
    u1,u2=g(-2,2),g(-2,2); r1,r2=g(0.3,1.5),g(0.3,1.5); v1=g(-2.5,2.5); v2=g(-2.5,2.5)
    Qs=[(0.0,0.0),(g(-3,3),g(-3,3))]
    for Q in Qs:
        for lab,p1,p2,Dv in (('X',[Q[0]+u1,Q[1]+v1],[Q[0]+u2,Q[1]+v2],[1.0,0.0]),('X',[Q[0]+u1,Q[1]+v1],[Q[0]+u2,Q[1]+v2],[-1.0,0.0]),
                              ('Y',[Q[0]+v1,Q[1]+u1],[Q[0]+v2,Q[1]+u2],[0.0,1.0]),('Y',[Q[0]+v1,Q[1]+u1],[Q[0]+v2,Q[1]+u2],[0.0,-1.0])):
            ol=fillinwp2(p1+[0.0],p2+[0.0],[Q[0],Q[1],0.0],Dv+[0.0],r1,r2)
            m=wp(p1,p2,list(Q),Dv,r1,r2); k='rand %s Q%s '%(lab,'0' if Q==(0.0,0.0) else 'T')
            st[k+'n']+=1; st[k+'decision']+=(m is not None)==ol[0]
            if ol[0]: st[k+'fits']+=1; st[k+'all bit']+=eq(m,1,ol[1],ol[2])
for k in sorted(st): print(k, st[k])
