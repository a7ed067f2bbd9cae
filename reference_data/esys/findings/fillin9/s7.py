"""Y line, kk = 0 (A.x = 0, linear case): library x for D+ / D- vs exact and simple forms"""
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
    # exact
    e0 = ((F(v2)**2+F(u2)**2)-(F(v1)**2+F(u1)**2)-F(r2)**2+F(r1)**2)/2
    Y0 = e0/(F(u2)-F(u1))
    # (x - v2)^2 + (Y0 - u2)^2 = (x + r2)^2 -> x = ((v2^2 - r2^2) + (Y0-u2)^2)/(2(v2+r2))
    xe = ((F(v2)**2 - F(r2)**2) + (Y0-F(u2))**2)/(2*(F(v2)+F(r2)))
    # candidate (transplant)
    e0f = 0.5*((((v2*v2+u2*u2) - (v1*v1+u1*u1)) - r2*r2) + r1*r1); Y0f = e0f/(u2-u1)
    qb = 2*(-v2) - 2*r2; qc = ((Y0f*Y0f) + ((v2*v2+u2*u2) - 2*(u2*Y0f))) - r2*r2
    xc = -qc/qb
    ux = math.ulp(float(xe))
    st['n']+=1; st['same']+=a[1][0]==b[1][0]; st['cand=D+']+=xc==a[1][0]; st['cand=D-']+=xc==b[1][0]
    st['Y0 exact']+= F(Y0f)==Y0
    if n<25:
        print('D+ %6.1f D- %6.1f cand %6.1f  ulp(x)'%(float((F(a[1][0])-xe)/F(ux)), float((F(b[1][0])-xe)/F(ux)), float((F(xc)-xe)/F(ux))),
              'y:', float((F(a[1][1])-Y0)/F(ux)), float((F(b[1][1])-Y0)/F(ux)), 'Y0ex', F(Y0f)==Y0, 'x %.3f y %.3f'%(float(xe), float(Y0)))
        n+=1
print(st)
