"""decision differences D+/D- over all exact-answer cases (X and Y lines); wall-crossing point of the row"""
import pickle, collections
from fractions import Fraction as F
D = pickle.load(open('/tmp/f9/yex.pkl','rb'))
st=collections.Counter()
for (cl,yc), L in D.items():
    for c,res in L:
        u1, v1, u2, v2, r1, r2, X, R, o = c
        kk=(F(v2)+F(r2))-(F(v1)+F(r1)); du=F(u2)-F(u1)
        e0=((F(u2)**2+F(v2)**2)-(F(u1)**2+F(v1)**2)-F(r2)**2+F(r1)**2)/2
        x0 = e0/du if du else None     # row meets the wall (r = 0) at x0
        for ln in 'XY':
            a=res[ln,1.0][0]; b=res[ln,-1.0][0]
            st[ln+' n']+=1
            if a!=b:
                st[ln+' differ']+=1
                print(ln,'ok+',a,'ok-',b,c[:8],'x0',x0, 'X-x0', (F(X)-x0) if x0 is not None else None, 'R', R)
        if x0 is not None and abs(x0)==F(3,2): st['x0=+-1.5']+=1
print(st)
