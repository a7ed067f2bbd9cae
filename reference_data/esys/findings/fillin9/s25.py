"""Y line: y from the y-free quadratic (x = X0 + X1*y, division by A.x) -- score y"""
import pickle, collections, math
from yc import ycand
D = pickle.load(open('/tmp/f9/yex.pkl','rb'))
st=collections.Counter()
def yquad(P1,P2,r1,r2,disc,form):
    a=(P2[0]-P1[0],P2[1]-P1[1]); n1=P1[0]*P1[0]+P1[1]*P1[1]; n2=P2[0]*P2[0]+P2[1]*P2[1]
    e0=0.5*(((n2-n1)-r2*r2)+r1*r1); e1=r1-r2; Ax=a[0]-e1; Ay=a[1]
    if Ax==0: return []
    X0=e0/Ax; X1=-Ay/Ax
    P,rq=(P2,r2) if disc==2 else (P1,r1)
    W=(X0-P[0],-P[1]); S=X0+rq; R1=X1
    qa=(X1*X1+1.0)-R1*R1
    if form==1: qa=1.0
    qb=2*(W[0]*X1+W[1])-2*S*R1; qc=((X0*X0)+((P[0]*P[0]+P[1]*P[1])-2*(P[0]*X0)))-S*S
    if qa==0: return [-qc/qb]
    d=qb*qb-4*qa*qc
    if d<0: return []
    s=math.sqrt(d); return [(-qb-s)/(2*qa),(-qb+s)/(2*qa)]
for (cl,yc), L in D.items():
    for c, res in L[:1500]:
        u1, v1, u2, v2, r1, r2, X, R, o = c
        for disc in (1,2):
          for form in (0,1):
            ys=yquad((v1,u1),(v2,u2),r1,r2,disc,form)
            for sg in (1.0,-1.0):
                ol=res['Y',sg]
                if not ol[0]: continue
                k='%s d%d f%d '%(yc,disc,form); st[k+'n']+=1
                st[k+'y in roots']+= ol[1][1] in ys
for k in sorted(st): print(k, st[k])
