# 2D FillIn, general radii: candidate = Cramer numerators N = N0 + N1 r (pivot p1), quadratic referred to p3:
#   |N|^2/D^2 + (n3 - 2 p3.N/D) - (r + r3)^2 = 0   (equal-radius form 'c' of s2fam.py, exact there)
import sys, math, itertools
sys.path.insert(0,'../fillin2')
from vec import load
def rhs(nj,n1,rj,r1,v):
    if v==0: return 0.5*((nj-n1)-(rj*rj-r1*r1))
    if v==1: return 0.5*((nj-n1)+(r1*r1-rj*rj))
    if v==2: return 0.5*(nj-n1-rj*rj+r1*r1)
    if v==3: return 0.5*((nj-rj*rj)-(n1-r1*r1))
    if v==4: return 0.5*((nj-n1)-(rj-r1)*(rj+r1))
    if v==5: return 0.5*(nj-n1)+0.5*(r1*r1-rj*rj)
    if v==6: return 0.5*(nj-n1)-0.5*(rj*rj-r1*r1)
    if v==7: return 0.5*((nj-n1)+(r1-rj)*(r1+rj))
def solve(qa,qb,qc):
    d=qb*qb-4.0*qa*qc
    if d<0: return None
    s=math.sqrt(d); rts=[x for x in ((-qb-s)/(2.0*qa),(-qb+s)/(2.0*qa)) if x>0]
    return min(rts) if rts else None
def cand(p,rs,v,sg,qbv,mv):
    (x1,y1),(x2,y2),(x3,y3)=p; r1,r2,r3=rs
    n=[x*x+y*y for x,y in p]
    ax,ay,cx,cy=x2-x1,y2-y1,x3-x1,y3-y1
    e0=rhs(n[1],n[0],r2,r1,v); f0=rhs(n[2],n[0],r3,r1,v)
    e1=(r1-r2) if sg==0 else -(r2-r1); f1=(r1-r3) if sg==0 else -(r3-r1)
    D=ax*cy-ay*cx; DD=D*D
    N0x=e0*cy-ay*f0; N0y=ax*f0-e0*cx; N1x=e1*cy-ay*f1; N1y=ax*f1-e1*cx
    qa=(N1x*N1x+N1y*N1y)/DD-1.0
    if qbv==0: qb=2.0*(N0x*N1x+N0y*N1y)/DD-2.0*(x3*N1x+y3*N1y)/D-2.0*r3
    elif qbv==1: qb=2.0*((N0x*N1x+N0y*N1y)/DD-(x3*N1x+y3*N1y)/D-r3)
    elif qbv==2: qb=2.0*(N0x*N1x+N0y*N1y)/DD+(-2.0*(x3*N1x+y3*N1y)/D-2.0*r3)
    elif qbv==3: qb=2.0*((N0x*N1x+N0y*N1y)/DD-((x3*N1x+y3*N1y)/D+r3))
    qc=(N0x*N0x+N0y*N0y)/DD+(n[2]-2.0*(x3*N0x+y3*N0y)/D)-r3*r3
    R=solve(qa,qb,qc)
    if R is None: return None
    if mv==0: M=((N0x+N1x*R)/D,(N0y+N1y*R)/D)
    elif mv==1: M=(N0x/D+N1x/D*R,N0y/D+N1y/D*R)
    elif mv==2: M=(N0x/D+(N1x/D)*R,N0y/D+(N1y/D)*R)
    elif mv==3:
        e=e0+e1*R; f=f0+f1*R; M=((e*cy-ay*f)/D,(ax*f-e*cx)/D)
    elif mv==4:
        e=rhs(n[1],n[0],r2+R,r1+R,v); f=rhs(n[2],n[0],r3+R,r1+R,v); M=((e*cy-ay*f)/D,(ax*f-e*cx)/D)
    return R,M
rows=[(inp,out) for kind,inp,ok,out in load('fillin2d') if ok]
res={}
for v,sg,qbv in itertools.product(range(8),(0,),range(4)):
    cr=0; cm=[0]*5
    for inp,out in rows:
        p=[(inp[0],inp[1]),(inp[3],inp[4]),(inp[6],inp[7])]; rs=inp[9:12]
        for mv in range(5):
            c=cand(p,rs,v,sg,qbv,mv)
            if c is None: continue
            R,M=c
            if mv==0: cr+=R==out[3]
            cm[mv]+=(R==out[3] and M[0]==out[0] and M[1]==out[1])
    print(v,sg,qbv,'r',cr,'all(M variants)',cm,len(rows),flush=True)
