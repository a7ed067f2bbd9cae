"""search: X line cases where ok(D+) != ok(D-); print transplant roots"""
import sys, random, math, collections; sys.path.insert(0,'../fillin'); sys.path.insert(0,'../fillin8')
from oracle import fillinwp2
random.seed(31)
def g(a,b,k=64): return round(random.uniform(a,b)*k)/k
st=collections.Counter(); n=0
for it in range(20000):
    u1,u2 = g(-2,2), g(-2,2); r1,r2 = g(0.2,1.0), g(0.2,1.0); v1 = g(0.1,2.0); v2 = g(0.1,2.0)
    a = fillinwp2([u1,v1,0],[u2,v2,0],[0,0,0],[1,0,0],r1,r2)
    b = fillinwp2([u1,v1,0],[u2,v2,0],[0,0,0],[-1,0,0],r1,r2)
    st['n']+=1
    if a[0]!=b[0]:
        st['differ']+=1
        P1=(u1,v1); P2=(u2,v2)
        a_=(P2[0]-P1[0],P2[1]-P1[1]); n1=P1[0]**2+P1[1]**2; n2=P2[0]**2+P2[1]**2
        e0=0.5*(((n2-n1)-r2*r2)+r1*r1); e1=r1-r2; Ax=a_[0]; Ay=a_[1]-e1
        if Ay==0: print('Ay=0', (u1,v1,u2,v2,r1,r2), a[0], b[0]); continue
        Y0=e0/Ay; Y1=-Ax/Ay
        W=(-P2[0],Y0-P2[1]); S=Y0+r2
        qa=(1+Y1*Y1)-Y1*Y1; qb=2*(W[0]+W[1]*Y1)-2*S*Y1; qc=(Y0*Y0+(n2-2*(P2[1]*Y0)))-S*S
        d=qb*qb-4*qa*qc; sq=math.sqrt(d) if d>=0 else float('nan')
        xs=[(-qb-sq)/(2*qa),(-qb+sq)/(2*qa)]
        if n<30: print('ok+',a[0],'ok-',b[0],'Y1 %.4f qa-1 %g d %.4g xs %s rs %s'%(Y1,qa-1,d,['%.4f'%x for x in xs],['%.4f'%(Y0+Y1*x) for x in xs]), (u1,v1,u2,v2,r1,r2), a[1][:2] if a[0] else b[1][:2]); n+=1
print(st)
