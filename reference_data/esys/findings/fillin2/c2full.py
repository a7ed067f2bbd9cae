import math, itertools
from vec import load
rows=load('fillin2d')
def variants():
    for rhsf in ('A','B','C','D'):
      for quad in ('q1','q2','q3','q4'):
        for root in ('std','std2','stable'):
          yield rhsf,quad,root
def fit(inp,var):
    rhsf,quad,root=var
    p=[inp[0:2],inp[3:5],inp[6:8]]; r=inp[9:12]
    p1=p[0]; r1=r[0]
    n1=p1[0]*p1[0]+p1[1]*p1[1]
    a,b=p[1][0]-p1[0],p[1][1]-p1[1]; c,d=p[2][0]-p1[0],p[2][1]-p1[1]
    def rhs(j):
        nj=p[j][0]*p[j][0]+p[j][1]*p[j][1]
        if rhsf=='A': return 0.5*((nj-n1)-(r[j]*r[j]-r1*r1)), r1-r[j]
        if rhsf=='B': return 0.5*(nj-n1)+0.5*(r1*r1-r[j]*r[j]), r1-r[j]
        if rhsf=='C': return 0.5*((nj-n1)+(r1*r1-r[j]*r[j])), r1-r[j]
        if rhsf=='D': return 0.5*(nj-n1-r[j]*r[j]+r1*r1), r1-r[j]
    e0,e1=rhs(1); f0,f1=rhs(2)
    det=a*d-b*c
    A=[(e0*d-b*f0)/det,(a*f0-e0*c)/det]
    B=[(e1*d-b*f1)/det,(a*f1-e1*c)/det]
    if quad=='q1':
        u=[A[0]-p1[0],A[1]-p1[1]]
        qa=B[0]*B[0]+B[1]*B[1]-1.0; qb=2.0*(u[0]*B[0]+u[1]*B[1]-r1); qc=u[0]*u[0]+u[1]*u[1]-r1*r1
    elif quad=='q2':
        u=[A[0]-p1[0],A[1]-p1[1]]
        qa=B[0]*B[0]+B[1]*B[1]-1.0; qb=2.0*(u[0]*B[0]+u[1]*B[1])-2.0*r1; qc=u[0]*u[0]+u[1]*u[1]-r1*r1
    elif quad=='q3':
        u=[A[0]-p1[0],A[1]-p1[1]]
        qa=B[0]*B[0]+B[1]*B[1]-1.0; qb=(u[0]*B[0]+u[1]*B[1]-r1); qc=u[0]*u[0]+u[1]*u[1]-r1*r1
    elif quad=='q4':
        u=[A[0]-p1[0],A[1]-p1[1]]
        qa=(B[0]*B[0]+B[1]*B[1])-1.0; qb=2.0*(u[0]*B[0]+u[1]*B[1]-r1); qc=(u[0]*u[0]+u[1]*u[1])-r1*r1
    if quad=='q3':
        disc=qb*qb-qa*qc
        if disc<0: return None
        s=math.sqrt(disc); rts=[(-qb-s)/qa,(-qb+s)/qa]
    else:
        disc=qb*qb-4.0*qa*qc
        if disc<0: return None
        s=math.sqrt(disc)
        if root=='std': rts=[(-qb-s)/(2.0*qa),(-qb+s)/(2.0*qa)]
        elif root=='std2': rts=[(-qb-s)/2.0/qa,(-qb+s)/2.0/qa]
        else:
            qq=-0.5*(qb+math.copysign(s,qb)); rts=[qq/qa,qc/qq]
    rts=[x for x in rts if x>0]
    if not rts: return None
    R=min(rts)
    return [A[0]+B[0]*R,A[1]+B[1]*R,R]
best=[]
for var in variants():
    n=0; m=[0,0,0,0]
    for kind,inp,ok,out in rows:
        if not ok: continue
        n+=1
        try: res=fit(inp,var)
        except ZeroDivisionError: res=None
        if res is None: continue
        e=[res[0]==out[0],res[1]==out[1],res[2]==out[3]]
        m[0]+=e[0]; m[1]+=e[1]; m[2]+=e[2]; m[3]+=all(e)
    best.append((m,var))
best.sort(key=lambda t:-t[0][3])
for b in best[:12]: print(b)
