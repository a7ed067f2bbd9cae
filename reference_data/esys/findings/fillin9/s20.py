"""Y line kk=0: y = B + (Y0 - B) for bases B (incl. sigma * y-even quantities)"""
import sys, random, collections, math; sys.path.insert(0,'../fillin')
from oracle import fillinwp2
random.seed(7)
def g(a,b,k=256): return round(random.uniform(a,b)*k)/k
st=collections.Counter()
for it in range(600):
    u1,u2 = g(-2,2), g(-2,2); r1,r2 = g(0.3,1.5), g(0.3,1.5); v1 = g(0.1,2.5); v2 = v1 + r1 - r2
    if v2 <= 0 or u1==u2: continue
    P1=(v1,u1); P2=(v2,u2)
    n1=v1*v1+u1*u1; n2=v2*v2+u2*u2
    e0=0.5*(((n2-n1)-r2*r2)+r1*r1); Y0=e0/(u2-u1)
    for sg in (1.0,-1.0):
        ol=fillinwp2([v1,u1,0],[v2,u2,0],[0,0,0],[0.0,sg,0],r1,r2)
        if not ol[0]: continue
        x=ol[1][0]; yl=ol[1][1]
        qs={'v1':v1,'v2':v2,'r1':r1,'r2':r2,'k1':v1+r1,'k2':v2+r2,'x':x,'n1':n1,'n2':n2,'u1':u1,'u2':u2,'du':u2-u1,'x+r1':x+r1,'x+r2':x+r2,
            'e0':e0,'1':1.0,'2':2.0,'4':4.0}
        st['n']+=1; st['Y0']+= yl==Y0
        for nm,q in qs.items():
            for sgn,lab in ((sg,'sg*'),(-sg,'-sg*'),(1.0,'+'),(-1.0,'-')):
                B=sgn*q
                st[lab+nm]+= yl==B+(Y0-B)
for k,v in sorted(st.items(), key=lambda t:-t[1])[:30]: print(k, v)
