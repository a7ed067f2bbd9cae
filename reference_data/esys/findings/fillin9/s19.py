"""Y line kk=0: error vector (dx, dy) of the library vs exact, against M-P1, M-P2"""
import sys, random, collections, math; sys.path.insert(0,'../fillin')
from oracle import fillinwp2
from fractions import Fraction as F
random.seed(7)
def g(a,b,k=256): return round(random.uniform(a,b)*k)/k
n=0
for it in range(600):
    u1,u2 = g(-2,2), g(-2,2); r1,r2 = g(0.3,1.5), g(0.3,1.5); v1 = g(0.1,2.5); v2 = v1 + r1 - r2
    if v2 <= 0 or u1==u2: continue
    e0 = ((F(v2)**2+F(u2)**2)-(F(v1)**2+F(u1)**2)-F(r2)**2+F(r1)**2)/2
    Y0 = e0/(F(u2)-F(u1))
    xe = ((F(v2)**2 - F(r2)**2) + (Y0-F(u2))**2)/(2*(F(v2)+F(r2)))
    out=[]
    for sg in (1.0,-1.0):
        ol=fillinwp2([v1,u1,0],[v2,u2,0],[0,0,0],[0.0,sg,0],r1,r2)
        if not ol[0]: break
        out.append((float((F(ol[1][0])-xe)*2**52), float((F(ol[1][1])-Y0)*2**52)))
    if len(out)<2: continue
    print('dx,dy D+ (%6.2f,%6.2f) D- (%6.2f,%6.2f)  M-P1 (%.3f,%.3f) M-P2 (%.3f,%.3f)'%(out[0]+out[1]+(float(xe)-v1,float(Y0)-u1,float(xe)-v2,float(Y0)-u2)))
    n+=1
    if n>20: break
