"""X line, du = 0: library x for D+ and D- against exact; r"""
import sys, random, collections, math; sys.path.insert(0,'../fillin')
from oracle import fillinwp2
from fractions import Fraction as F
random.seed(2)
def g(a,b,k=256): return round(random.uniform(a,b)*k)/k
def L(p1,p2,D,r1,r2): return fillinwp2(p1+[0.0],p2+[0.0],[0.0,0.0,0.0],D+[0.0],r1,r2)
n=0
for it in range(400):
    u = g(-2,2); r1,r2 = g(0.3,1.5), g(0.3,1.5); v1 = g(0.1,2.5); v2 = g(0.1,2.5)
    a = L([u,v1],[u,v2],[1.0,0.0],r1,r2); b = L([u,v1],[u,v2],[-1.0,0.0],r1,r2)
    if not a[0]: continue
    c = L([0.0,v1],[0.0,v2],[1.0,0.0],r1,r2)
    ul = math.ulp(a[1][0])
    # exact y = alpha
    kk = F(v2+r2)-F(v1+r1); h = (F(v2)**2-F(r2)**2)-(F(v1)**2-F(r1)**2)
    al = h/(2*kk)
    W = (al+F(r2))**2-(al-F(v2))**2
    print('u',u,'r-al ulps',float((F(a[2])-al)/F(math.ulp(a[2]))), float((F(b[2])-al)/F(math.ulp(a[2]))),
          ' x-u:', (a[1][0]-u)/ul, (b[1][0]+u)/ul, 'u0', c[1][0]/ul, 'W', float(W), 'sqrtW', math.sqrt(float(W))/ul)
    n+=1
    if n>25: break
