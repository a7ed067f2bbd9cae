import sys, math, itertools
exec(open('/tmp/f6/rq.py').read().split("def cands")[0])
def roots(qa,qb,qc):
    disc=qb*qb-4*qa*qc
    if not disc>=0: return None
    s=math.sqrt(disc)
    rr=[x for x in ((-qb-s)/(2*qa),(-qb+s)/(2*qa)) if x>0 and math.isfinite(x)]
    return min(rr) if rr else None
pre=[]
for ps,rs,o in C:
    P=[parts(ps,rs,k,ef,lambda rj,r1:r1-rj) for k in range(3)]
    X0=[p[0]/p[2] for p in P]; X1=[p[1]/p[2] for p in P]
    pre.append((X0,X1,ps[3],rs[3],n2(ps[3]),o[2]))
QA={'d-1':lambda X0,X1,p,r,n: dot(X1,X1)-1}
QB={
 'b1 2a-2b-2r':lambda X0,X1,p,r,n: 2*dot(X0,X1)-2*dot(p,X1)-2*r,
 'b2 2(a-b)-2r':lambda X0,X1,p,r,n: 2*(dot(X0,X1)-dot(p,X1))-2*r,
 'b3 2(a-b-r)':lambda X0,X1,p,r,n: 2*((dot(X0,X1)-dot(p,X1))-r),
 'b4 2a-(2b+2r)':lambda X0,X1,p,r,n: 2*dot(X0,X1)-(2*dot(p,X1)+2*r),
 'b5 2(X0-p).X1-2r':lambda X0,X1,p,r,n: 2*dot([a-b for a,b in zip(X0,p)],X1)-2*r,
 'b6 2a-2(b+r)':lambda X0,X1,p,r,n: 2*dot(X0,X1)-2*(dot(p,X1)+r),
}
QC={
 'c1 a+(n-2b)-r2':lambda X0,X1,p,r,n: dot(X0,X0)+(n-2*dot(p,X0))-r*r,
 'c2 (a-2b)+n-r2':lambda X0,X1,p,r,n: ((dot(X0,X0)-2*dot(p,X0))+n)-r*r,
 'c3 a-2b+(n-r2)':lambda X0,X1,p,r,n: (dot(X0,X0)-2*dot(p,X0))+(n-r*r),
 'c4 |X0-p|2-r2':lambda X0,X1,p,r,n: dot([a-b for a,b in zip(X0,p)],[a-b for a,b in zip(X0,p)])-r*r,
 'c5 (a+n)-2b-r2':lambda X0,X1,p,r,n: ((dot(X0,X0)+n)-2*dot(p,X0))-r*r,
 'c6 a+(n-2b-r2)':lambda X0,X1,p,r,n: dot(X0,X0)+((n-2*dot(p,X0))-r*r),
}
res=[]
for (an,af),(bn,bf),(cn,cf) in itertools.product(QA.items(),QB.items(),QC.items()):
    m=sum(roots(af(*x[:5]),bf(*x[:5]),cf(*x[:5]))==x[5] for x in pre)
    res.append((m,bn,cn))
res.sort(reverse=True)
for x in res[:8]: print(x)
