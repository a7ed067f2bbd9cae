"""Y line class p/n: histograms of y error (ulp of X) and x error (ulp of R); correlation"""
import pickle, collections, math
from fractions import Fraction as F
D = pickle.load(open('/tmp/f9/yex.pkl','rb'))
hy=collections.Counter(); hx=collections.Counter(); hyabs=collections.Counter(); n=0
for (cl,yc), L in D.items():
    if yc!='p': continue
    for c, res in L:
        u1, v1, u2, v2, r1, r2, X, R, o = c
        ol=res['Y',1.0]
        if not ol[0]: continue
        ey = float((F(ol[1][1])-F(X))/F(math.ulp(X))) if X else None
        ex = float((F(ol[1][0])-F(R))/F(math.ulp(R)))
        hx[round(ex)]+=1
        if ey is not None: hy[round(ey)]+=1; hyabs[round(float((F(ol[1][1])-F(X))*2**52))]+=1
        if n<15 and ey: print('ex %.1f ey %.1f X %.4f  ey_abs*2^52 %.3f  u1 %.3f u2 %.3f'%(ex,ey,X,float((F(ol[1][1])-F(X))*2**52),u1,u2)); n+=1
print('x', sorted(hx.items())[:40]); print('y', sorted(hy.items())); print('yabs', sorted(hyabs.items()))
