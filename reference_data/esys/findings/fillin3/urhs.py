# unequal radii: the constant rhs e_j, on generic one-radius-different cases (u1.pkl) and the 1064 vectors
import pickle, math, sys
sys.path.insert(0,'../fillin2')
from vec import load
from ucand import solve, dot
def rhs(nj,n1,rj,r1,v):
    return [lambda:0.5*((nj-n1)-(rj*rj-r1*r1)), lambda:0.5*((nj-n1)+(r1*r1-rj*rj)),
            lambda:0.5*(nj-n1-rj*rj+r1*r1), lambda:0.5*((nj-rj*rj)-(n1-r1*r1)),
            lambda:0.5*((nj-n1)-(rj-r1)*(rj+r1)), lambda:0.5*(nj-n1)+0.5*(r1*r1-rj*rj),
            lambda:0.5*(nj-n1)-0.5*(rj*rj-r1*r1), lambda:0.5*((nj-n1)+(r1-rj)*(r1+rj)),
            lambda:0.5*(nj-n1)-0.5*(rj-r1)*(rj+r1), lambda:0.5*(nj-n1)+0.5*(r1-rj)*(r1+rj),
            lambda:0.5*((nj-n1)-(rj*rj-r1*r1)), lambda:0.5*(nj-n1)+(0.5*(r1*r1)-0.5*(rj*rj))][v]()
NV=12
def fill2(P,rs,v):
    (x1,y1),(x2,y2),(x3,y3)=P; r1,r2,r3=rs
    n=[x*x+y*y for x,y in P]
    ax,ay,cx,cy=x2-x1,y2-y1,x3-x1,y3-y1
    e0=rhs(n[1],n[0],r2,r1,v); f0=rhs(n[2],n[0],r3,r1,v); e1=r1-r2; f1=r1-r3
    D=ax*cy-ay*cx; DD=D*D
    N0=(e0*cy-ay*f0,ax*f0-e0*cx); N1=(e1*cy-ay*f1,ax*f1-e1*cx)
    qa=N1[0]*N1[0]/DD+N1[1]*N1[1]/DD-1.0
    qb=2.0*dot(N0,N1)/DD-2.0*dot(P[2],N1)/D-2.0*r3
    qc=dot(N0,N0)/DD+(n[2]-2.0*dot(P[2],N0)/D)-r3*r3
    R=solve(qa,qb,qc)
    if R is None: return None
    return R,(N0[0]/D+N1[0]*R/D,N0[1]/D+N1[1]*R/D)
if __name__=="__main__":
    u1=pickle.load(open('u1.pkl','rb'))
    vec=[([(i[0],i[1]),(i[3],i[4]),(i[6],i[7])],i[9:12],(1,(o[0],o[1]),o[3])) for k,i,ok,o in load('fillin2d') if ok]
    for v in range(NV):
        row=[]
        for name,S in (('u1_0',u1[0]),('u1_1',u1[1]),('u1_2',u1[2]),('vec',vec)):
            m=0; mr=0
            for P,rs,o in S:
                c=fill2(P,rs,v)
                if c is None: continue
                mr+=c[0]==o[2]; m+=(c[0]==o[2] and c[1]==tuple(o[1][:2]))
            row.append('%s r %d all %d/%d'%(name,mr,m,len(S)))
        print(v,row)
