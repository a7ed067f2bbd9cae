# unequal radii with the 'power' c_j = n_j - r_j^2 in the rhs and the quadratic
import pickle, math, sys, itertools
sys.path.insert(0,'../fillin2')
from vec import load
from ucand import solve, dot
RH={'h0':lambda c,j:0.5*(c[j]-c[0]), 'h1':lambda c,j:0.5*c[j]-0.5*c[0]}
QCF={'q0':lambda N0,DD,D,p3,n3,c3,r3:dot(N0,N0)/DD+(n3-2.0*dot(p3,N0)/D)-r3*r3,
     'q1':lambda N0,DD,D,p3,n3,c3,r3:dot(N0,N0)/DD+(c3-2.0*dot(p3,N0)/D),
     'q2':lambda N0,DD,D,p3,n3,c3,r3:dot(N0,N0)/DD-2.0*dot(p3,N0)/D+c3,
     'q3':lambda N0,DD,D,p3,n3,c3,r3:(dot(N0,N0)/DD+(n3-2.0*dot(p3,N0)/D))-r3*r3}
def fill(P,rs,hv,qv):
    (x1,y1),(x2,y2),(x3,y3)=P; r1,r2,r3=rs
    n=[x*x+y*y for x,y in P]; c=[n[i]-rs[i]*rs[i] for i in range(3)]
    ax,ay,cx,cy=x2-x1,y2-y1,x3-x1,y3-y1
    e0=RH[hv](c,1); f0=RH[hv](c,2); e1=r1-r2; f1=r1-r3
    D=ax*cy-ay*cx; DD=D*D
    N0=(e0*cy-ay*f0,ax*f0-e0*cx); N1=(e1*cy-ay*f1,ax*f1-e1*cx)
    qa=N1[0]*N1[0]/DD+N1[1]*N1[1]/DD-1.0
    qb=2.0*dot(N0,N1)/DD-2.0*dot(P[2],N1)/D-2.0*r3
    qc=QCF[qv](N0,DD,D,P[2],n[2],c[2],r3)
    R=solve(qa,qb,qc)
    if R is None: return None
    return R,(N0[0]/D+N1[0]*R/D,N0[1]/D+N1[1]*R/D)
if __name__=="__main__":
    ucr=pickle.load(open('ucr.pkl','rb'))
    vec=[([(i[0],i[1]),(i[3],i[4]),(i[6],i[7])],i[9:12],(1,(o[0],o[1]),o[3])) for k,i,ok,o in load('fillin2d') if ok]
    for hv,qv in itertools.product(RH,QCF):
        row=[]
        for name,S in [('w%d'%w,ucr[w]) for w in range(4)]+[('vec',vec)]:
            mr=m=0
            for P,rs,o in S:
                c=fill(P,rs,hv,qv)
                if c is None: continue
                mr+=c[0]==o[2]; m+=(c[0]==o[2] and c[1]==tuple(o[1][:2]))
            row.append('%s %d/%d'%(name,mr,m))
        print(hv,qv,row,flush=True)
