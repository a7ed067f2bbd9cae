"""kk = 0 cases (A.y == 0): y-parameter transplant (x solved by /A.x) in the shifted frame: roots and r"""
import math, sys
sys.path.insert(0,'../fillin')
from oracle import fillinwp2
def dot(a,b): return a[0]*b[0]+a[1]*b[1]
def n2(p): return p[0]*p[0]+p[1]*p[1]
def yparam(p1,p2,Q,D,r1,r2,nsign=1,qd=1):
    n=[nsign*D[1],-nsign*D[0]]
    t1=dot([p1[0]-Q[0],p1[1]-Q[1]],D); t2=dot([p2[0]-Q[0],p2[1]-Q[1]],D); c=2*(abs(t1)+abs(t2))
    O=[Q[0]-c*D[0],Q[1]-c*D[1]]
    if dot(n,[p1[0]-Q[0],p1[1]-Q[1]])<0: n=[-n[0],-n[1]]
    P1=[p1[0]-O[0],p1[1]-O[1]]; P2=[p2[0]-O[0],p2[1]-O[1]]
    a=[P2[0]-P1[0],P2[1]-P1[1]]; e0=0.5*(((n2(P2)-n2(P1))-r2*r2)+r1*r1); e1=r1-r2
    A=[a[0]-e1*n[0],a[1]-e1*n[1]]
    V0=[e0/A[0],0.0]; V1=[-A[1]/A[0],1.0]
    P=P1 if qd==1 else P2; rq=r1 if qd==1 else r2
    R0=dot(n,V0); R1=dot(n,V1); S=R0+rq
    qa=dot(V1,V1)-R1*R1; qb=2*(((dot(V0,V1)-P[0]*V1[0])-P[1]*V1[1])-S*R1); qc=(dot(V0,V0)+(n2(P)-2*dot(P,V0)))-S*S
    out=[]
    if qa==0: zs=[-qc/qb]
    else:
        d=qb*qb-4*qa*qc; s=math.sqrt(d); zs=[(-qb-s)/(2*qa),(-qb+s)/(2*qa)]
    for z in zs:
        ML=[V0[0]+V1[0]*z,V0[1]+V1[1]*z]; out.append(([O[0]+ML[0],O[1]+ML[1]], dot(n,ML)))
    return qa,out
for p1,p2,r1,r2 in (([1.796875,-0.5078125],[1.26953125,-0.57421875],1.16796875,1.1015625),([1.23828125,-0.0859375],[1.80078125,-0.19921875],1.26953125,1.15625)):
    for D in ([1.0,0.0],[-1.0,0.0]):
        lib=fillinwp2(p1+[0],p2+[0],[0,0,0],D+[0],r1,r2)
        print('lib',lib)
        for qd in (1,2): print('   disc',qd, yparam(p1,p2,[0.0,0.0],D,r1,r2,1,qd))
