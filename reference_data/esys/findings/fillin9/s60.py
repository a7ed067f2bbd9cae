"""X line du=0: base point variants with xB = -sigma*4|u1|: (a) shift everything (proxy), (b) V0=(xB, Y(xB)), P rel. Q"""
import sys, pickle, math, collections; sys.path.insert(0,'../fillin')
from oracle import fillinwp2
from s57 import T
cases = pickle.load(open('/tmp/f7/du0u.pkl','rb'))
def Tb(u1,v1,u2,v2,r1,r2,xB,yform):
    n1=u1*u1+v1*v1; n2=u2*u2+v2*v2
    e0=0.5*(((n2-n1)-r2*r2)+r1*r1); kk=(v2-v1)-(r1-r2); du=u2-u1
    Y1=-du/kk
    YB = (e0-du*xB)/kk if yform==0 else e0/kk+Y1*xB
    V0=(xB,YB); V1=(1.0,Y1); S=YB+r1; W=(V0[0]-u1,V0[1]-v1)
    qa=(1.0+Y1*Y1)-Y1*Y1; qb=2*(W[0]*V1[0]+W[1]*V1[1])-2*S*Y1
    qc=((V0[0]*V0[0]+V0[1]*V0[1])+(n1-2*(u1*V0[0]+v1*V0[1])))-S*S
    d=qb*qb-4*qa*qc
    if d<0: return None
    s=math.sqrt(d); zs=[(-qb-s)/(2*qa),(-qb+s)/(2*qa)]
    best=None
    for z in zs:
        r=YB+Y1*z
        if r>0 and (best is None or r<best[1]): best=(z,r)
    if best is None: return None
    z=best[0]; return xB+z, YB+Y1*z
st=collections.Counter()
for cs in cases:
    u1, v1, u2, v2, r1, r2, o, o0 = cs
    for sg in (1.0,-1.0):
        lib=fillinwp2([u1,v1,0],[u2,v2,0],[0,0,0],[sg,0,0],r1,r2)
        xB=-sg*4*abs(u1)
        for yf in (0,1):
            b=Tb(u1,v1,u2,v2,r1,r2,xB,yf)
            st['V0 at xB yform%d x'%yf]+= b is not None and b[0]==lib[1][0]
        t=T(u1-xB,v1,u2-xB,v2,r1,r2,1)
        st['shift x']+= t is not None and xB+t[0]==lib[1][0]
for k in sorted(st): print(k, st[k])
