"""Y line class p: y output vs row at lib x, D+ and D-"""
import pickle, collections, math
from fractions import Fraction as F
from yc import ycand
D = pickle.load(open('/tmp/f9/yex.pkl','rb'))
st=collections.Counter(); n=0
for (cl,yc), L in D.items():
    if yc!='p': continue
    for c, res in L:
        u1, v1, u2, v2, r1, r2, X, R, o = c
        a, b = res['Y',1.0], res['Y',-1.0]
        if not (a[0] and b[0]): continue
        cc = ycand((v1,u1),(v2,u2),r1,r2,1.0); I=cc[2]
        row = lambda x: I['Y0'] + I['Y1']*x
        # exact row at lib x
        du = F(u2)-F(u1); kk=(F(v2)+F(r2))-(F(v1)+F(r1))
        ex = lambda x: F(I['Y0']) - kk/du*F(x)
        ua = math.ulp(X) if X else 2**-60
        ya = [(ol[1][1]-row(ol[1][0]))/ua for ol in (a,b)]
        ye = [float((F(ol[1][1])-ex(ol[1][0]))/F(ua)) for ol in (a,b)]
        xe = [float((F(ol[1][0])-F(R))/F(math.ulp(R))) for ol in (a,b)]
        st['n']+=1; st['y+ row']+=ya[0]==0; st['y- row']+=ya[1]==0
        if n<30: print('x err ulp', xe, ' y-row(x) ulp(X)', ya, ' y-exactrow(x)', ['%.2f'%v for v in ye], 'Y1 %.3f X %.3f'%(I['Y1'],X)); n+=1
print(st)
