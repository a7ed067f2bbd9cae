"""Y line, kk = 0 family: forms of y given lib x"""
import sys, random, collections, math; sys.path.insert(0,'../fillin')
from oracle import fillinwp2
random.seed(7)
def g(a,b,k=256): return round(random.uniform(a,b)*k)/k
def L(p1,p2,D,r1,r2): return fillinwp2(p1+[0.0],p2+[0.0],[0.0,0.0,0.0],D+[0.0],r1,r2)
st=collections.Counter()
for it in range(600):
    u1,u2 = g(-2,2), g(-2,2); r1,r2 = g(0.3,1.5), g(0.3,1.5); v1 = g(0.1,2.5); v2 = v1 + r1 - r2
    if v2 <= 0 or u1==u2: continue
    P1=(v1,u1); P2=(v2,u2)
    a=(P2[0]-P1[0],P2[1]-P1[1]); n1=P1[0]*P1[0]+P1[1]*P1[1]; n2=P2[0]*P2[0]+P2[1]*P2[1]
    e0=0.5*(((n2-n1)-r2*r2)+r1*r1); Y0=e0/a[1]
    for sg in (1.0,-1.0):
        ol=L(list(P1),list(P2),[0.0,sg],r1,r2)
        if not ol[0]: continue
        x=ol[1][0]; yl=ol[1][1]
        fs={'Y0':Y0}
        for i,(v,u,r) in enumerate(((v1,u1,r1),(v2,u2,r2)),1):
            args={'A':(x+r)*(x+r)-(x-v)*(x-v),'B':(x+r)**2-((x-v)**2),'C':(2*x+r-v)*(r+v),'D':((x+r)+(x-v))*((x+r)-(x-v)),
                  'E':(r+v)*(2*x+(r-v)),'F':2*x*(r+v)+(r*r-v*v),'G':(2*x*(r+v)+r*r)-v*v}
            for an,ag in args.items():
                if ag<0: continue
                sq=math.sqrt(ag)
                fs['c%d%s+'%(i,an)]=u+sq; fs['c%d%s-'%(i,an)]=u-sq
            fs['rel%d'%i]=u+(Y0-u)
        k='s%+d '%sg; st[k+'n']+=1
        hit=[f for f,v in fs.items() if v==yl]
        for f in hit: st[k+f]+=1
        st[k+'any']+=bool(hit)
for k in sorted(st): print(k, st[k])
