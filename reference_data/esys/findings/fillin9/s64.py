"""qb/qc/qa forms in the shifted model: vector file and exact-answer sets"""
import collections, pickle, itertools
from model9b import wp2
L=[l.split() for l in open('/work/main/reference_data/esys/findings/fillin/fillinwp2d_vectors.txt') if not l.startswith('#')]
vec=[]
for t in L:
    v=[float.fromhex(x) for x in t[1:]]
    if int(v[14]): vec.append((t[0],v[0:2],v[3:5],v[6:8],v[9:11],v[12],v[13],v[15:17],v[18]))
D=pickle.load(open('/tmp/f9/yex.pkl','rb'))
ex=[]
for (cl,yc),Lc in D.items():
    if cl=='ab' or yc=='pq': continue
    for cse,res in Lc[:250]:
        u1,v1,u2,v2,r1,r2,X,R,o=cse
        for sg in (1.0,-1.0):
            ol=res['Y',sg]
            if ol[0]: ex.append(('Y',[v1,u1],[v2,u2],[0.0,0.0],[0.0,sg],r1,r2,ol[1][:2],ol[2]))
            ol=res['X',sg]
            if ol[0]: ex.append(('X',[u1,v1],[u2,v2],[0.0,0.0],[sg,0.0],r1,r2,ol[1][:2],ol[2]))
res=[]
for bf,cf,af,qd in itertools.product(range(6),range(2),range(2),(1,2)):
    st=collections.Counter()
    for kind,p1,p2,Q,Dv,r1,r2,c,r in vec+ex:
        o=wp2(p1,p2,Q,Dv,r1,r2,bf,cf,af,qd)
        st[kind]+= o is not None and o[1]==r and o[0][0]==c[0] and o[0][1]==c[1]
    res.append((sum(st.values()),(bf,cf,af,qd),dict(st)))
res.sort(reverse=True)
print('sizes: vec A %d G %d, ex X %d Y %d'%(sum(1 for x in vec if x[0]=='A'),sum(1 for x in vec if x[0]=='G'),sum(1 for x in ex if x[0]=='X'),sum(1 for x in ex if x[0]=='Y')))
for r_ in res[:10]: print(r_)
