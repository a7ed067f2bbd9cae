"""final tallies for fillin9.md: model9 (shifted origin, disc 1) vs the plain transplant (c = 0) on
(1) fillin/fillinwp2d_vectors.txt, (2) exact-answer sets on X and Y lines, both D signs (/tmp/f9/yex.pkl from s3.py),
(3) fillin7's du = 0 sets (/tmp/f7/du0u0.pkl, du0u.pkl)."""
import collections, pickle, sys
sys.path.insert(0,'../fillin')
from oracle import fillinwp2
from model9 import wp2
st=collections.Counter()
L=[l.split() for l in open('/work/main/reference_data/esys/findings/fillin/fillinwp2d_vectors.txt') if not l.startswith('#')]
for t in L:
    v=[float.fromhex(x) for x in t[1:]]
    p1,p2,Q,D,r1,r2,ok,c,r=(v[0:2],v[3:5],v[6:8],v[9:11],v[12],v[13],int(v[14]),v[15:17],v[18])
    for cm in (0,1):
        o=wp2(p1,p2,Q,D,r1,r2,cm,1); k='vec %s c%d '%(t[0],cm)
        st[k+'n']+=1; st[k+'decision']+=(o is not None)==bool(ok)
        if ok:
            st[k+'fits']+=1
            if o: st[k+'r bit']+=o[1]==r; st[k+'all bit']+=o[1]==r and o[0][0]==c[0] and o[0][1]==c[1]
D=pickle.load(open('/tmp/f9/yex.pkl','rb'))
for (cl,yc),Lc in D.items():
    for cse,res in Lc[:800]:
        u1,v1,u2,v2,r1,r2,X,R,o=cse
        for ln in 'XY':
            for sg in (1.0,-1.0):
                ol=res[ln,sg]
                if not ol[0]: continue
                if ln=='X': p1=[u1,v1];p2=[u2,v2];Dv=[sg,0.0]; cls=cl
                else: p1=[v1,u1];p2=[v2,u2];Dv=[0.0,sg]; cls=yc
                for cm in (0,1):
                    m=wp2(p1,p2,[0.0,0.0],Dv,r1,r2,cm,1); k='ex %s-line class %s c%d '%(ln,cls,cm)
                    st[k+'n']+=1
                    if m: st[k+'all bit']+= m[1]==ol[2] and m[0][0]==ol[1][0] and m[0][1]==ol[1][1]
for fn in ('du0u0','du0u'):
    for cs in pickle.load(open('/tmp/f7/%s.pkl'%fn,'rb')):
        u1,v1,u2,v2,r1,r2=cs[:6]
        for sg in (1.0,-1.0):
            ol=fillinwp2([u1,v1,0],[u2,v2,0],[0,0,0],[sg,0,0],r1,r2)
            if not ol[0]: continue
            for cm in (0,1):
                m=wp2([u1,v1],[u2,v2],[0.0,0.0],[sg,0.0],r1,r2,cm,1); k='%s c%d '%(fn,cm)
                st[k+'n']+=1
                if m: st[k+'all bit']+= m[1]==ol[2] and m[0][0]==ol[1][0] and m[0][1]==ol[1][1]
for k in sorted(st): print(k, st[k])
