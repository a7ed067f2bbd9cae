import pickle, math, mpmath
from c2q import lin, quads, solve, S
mpmath.mp.dps=60
def exact(p1,p2,p3,rs):
    mp=mpmath.mpf
    P=[[mp(x) for x in p] for p in (p1,p2,p3)]; R=[mp(x) for x in rs]
    a,b=P[1][0]-P[0][0],P[1][1]-P[0][1]; c,d=P[2][0]-P[0][0],P[2][1]-P[0][1]
    n=[x[0]**2+x[1]**2 for x in P]
    e0=((n[1]-n[0])-(R[1]**2-R[0]**2))/2; f0=((n[2]-n[0])-(R[2]**2-R[0]**2))/2
    e1=R[0]-R[1]; f1=R[0]-R[2]; det=a*d-b*c
    A=[(e0*d-b*f0)/det,(a*f0-e0*c)/det]; B=[(e1*d-b*f1)/det,(a*f1-e1*c)/det]
    u=[A[0]-P[0][0],A[1]-P[0][1]]
    qa=B[0]**2+B[1]**2-1; qb=2*(u[0]*B[0]+u[1]*B[1]-R[0]); qc=u[0]**2+u[1]**2-R[0]**2
    s=mpmath.sqrt(qb*qb-4*qa*qc); rts=[x for x in ((-qb-s)/(2*qa),(-qb+s)/(2*qa)) if x>0]
    r=min(rts); return [A[0]+B[0]*r,A[1]+B[1]*r,r]
def ulp(x): return math.ulp(x)
for mode in ('r2',):
    le=[];ce=[]
    for p1,p2,p3,rs,o in S[mode][:40]:
        X=exact(p1,p2,p3,rs)
        A,B,n=lin(p1,p2,p3,rs,4); QA,QB,QC=quads(A,B,p1,rs[0],n[0])
        R=solve(QA['a0'],QB['b2'],QC['c8'])
        lib=[o[1][0],o[1][1],o[2]]
        print(' '.join('%6.2f'%float((mpmath.mpf(lib[k])-X[k])/ulp(float(X[k]))) for k in range(3)),' | ',
              '%6.2f'%float((mpmath.mpf(R)-X[2])/ulp(float(X[2]))), ' qa %.3g qb %.3g qc %.3g'%(QA['a0'],QB['b2'],QC['c8']))
