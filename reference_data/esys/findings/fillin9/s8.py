"""Y line, kk = 0: y output vs fl(e0/du), D+ and D-, in ulp(y)"""
import sys, random, collections, math; sys.path.insert(0,'../fillin')
from oracle import fillinwp2
from fractions import Fraction as F
random.seed(7)
def g(a,b,k=256): return round(random.uniform(a,b)*k)/k
def L(p1,p2,D,r1,r2): return fillinwp2(p1+[0.0],p2+[0.0],[0.0,0.0,0.0],D+[0.0],r1,r2)
st=collections.Counter(); n=0
for it in range(400):
    u1,u2 = g(-2,2), g(-2,2); r1,r2 = g(0.3,1.5), g(0.3,1.5); v1 = g(0.1,2.5); v2 = v1 + r1 - r2
    if v2 <= 0 or u1==u2: continue
    P1=[v1,u1]; P2=[v2,u2]
    a = L(P1,P2,[0.0,1.0],r1,r2); b = L(P1,P2,[0.0,-1.0],r1,r2)
    if not a[0]: continue
    e0f = 0.5*((((v2*v2+u2*u2) - (v1*v1+u1*u1)) - r2*r2) + r1*r1); Y0f = e0f/(u2-u1)
    uy = math.ulp(Y0f)
    st['n']+=1; st['y+ = Y0']+=a[1][1]==Y0f; st['y- = Y0']+=b[1][1]==Y0f
    if n<20: print('y-Y0 ulp', (a[1][1]-Y0f)/uy, (b[1][1]-Y0f)/uy, ' Y0 %.3f x %.3f  u1 %.3f u2 %.3f'%(Y0f, a[1][0], u1, u2)); n+=1
print(st)
