import pickle, itertools, math
S=pickle.load(open('d2c.pkl','rb'))
def lin(p1,p2,p3,rs,rh):
    P=[p1,p2,p3]; r1=rs[0]
    a,b=p2[0]-p1[0],p2[1]-p1[1]; c,d=p3[0]-p1[0],p3[1]-p1[1]
    n=[x[0]*x[0]+x[1]*x[1] for x in P]
    def R(j):
        if rh==0: return 0.5*((n[j]-n[0])-(rs[j]*rs[j]-r1*r1)), r1-rs[j]
        if rh==1: return 0.5*((n[j]-n[0])+(r1*r1-rs[j]*rs[j])), r1-rs[j]
        if rh==2: return 0.5*(n[j]-n[0]-rs[j]*rs[j]+r1*r1), r1-rs[j]
        if rh==3: return 0.5*(n[j]-n[0]+r1*r1-rs[j]*rs[j]), r1-rs[j]
        if rh==4: return 0.5*((n[j]-rs[j]*rs[j])-(n[0]-r1*r1)), r1-rs[j]
        if rh==5: return 0.5*((n[j]-n[0])-(rs[j]-r1)*(rs[j]+r1)), r1-rs[j]
        if rh==6: return 0.5*(n[j]-n[0]) + 0.5*(r1*r1-rs[j]*rs[j]), r1-rs[j]
        if rh==7: return 0.5*(n[j]-(n[0]+rs[j]*rs[j]-r1*r1)), r1-rs[j]
        if rh==8: return 0.5*(n[j]-(n[0]-r1*r1+rs[j]*rs[j])), r1-rs[j]
        if rh==9: return 0.5*(n[j]-n[0]-(rs[j]*rs[j]-r1*r1)), r1-rs[j]
    e0,e1=R(1); f0,f1=R(2)
    det=a*d-b*c
    A=[(e0*d-b*f0)/det,(a*f0-e0*c)/det]; B=[(e1*d-b*f1)/det,(a*f1-e1*c)/det]
    return A,B,n
def quads(A,B,p1,r1,n0):
    a0,a1=A; b0,b1=B; x,y=p1
    QA={'a0':b0*b0+b1*b1-1.0}
    QB={'b0':2.0*(a0*b0+a1*b1-x*b0-y*b1-r1),
        'b1':2.0*((a0-x)*b0+(a1-y)*b1-r1),
        'b2':2.0*(a0*b0+a1*b1-(x*b0+y*b1)-r1),
        'b3':2.0*(a0*b0+a1*b1)-2.0*(x*b0+y*b1)-2.0*r1,
        'b4':2.0*(a0*b0+a1*b1-(x*b0+y*b1+r1)),
        'b5':2.0*((a0*b0-x*b0)+(a1*b1-y*b1)-r1),
        'b6':2.0*(a0*b0-x*b0+a1*b1-y*b1-r1),
        'b7':2.0*((a0*b0+a1*b1)-(x*b0+y*b1)-r1),
        'b8':2.0*(b0*(a0-x)+b1*(a1-y))-2.0*r1}
    QC={'c0':a0*a0+a1*a1-2.0*(a0*x+a1*y)+n0-r1*r1,
        'c1':(a0-x)*(a0-x)+(a1-y)*(a1-y)-r1*r1,
        'c2':a0*a0+a1*a1-2.0*(a0*x+a1*y)+(n0-r1*r1),
        'c3':a0*a0+a1*a1+n0-2.0*(a0*x+a1*y)-r1*r1,
        'c4':(a0*a0+a1*a1)-2.0*(a0*x+a1*y)+(x*x+y*y)-r1*r1,
        'c5':a0*a0-2.0*a0*x+x*x+a1*a1-2.0*a1*y+y*y-r1*r1,
        'c6':a0*a0+a1*a1-2.0*a0*x-2.0*a1*y+n0-r1*r1,
        'c7':(a0*a0-2.0*a0*x+x*x)+(a1*a1-2.0*a1*y+y*y)-r1*r1,
        'c8':a0*a0+a1*a1-(2.0*(a0*x+a1*y)-n0)-r1*r1}
    return QA,QB,QC
def solve(qa,qb,qc):
    disc=qb*qb-4*qa*qc
    if disc<0: return None
    s=math.sqrt(disc); rts=[(-qb-s)/(2*qa),(-qb+s)/(2*qa)]
    rts=[x for x in rts if x>0]
    return min(rts) if rts else None
def run(T,rh,fm=0):
    cnt={}
    for p1,p2,p3,rs,o in T:
        A,B,n=lin(p1,p2,p3,rs,rh)
        QA,QB,QC=quads(A,B,p1,rs[0],n[0])
        for kb,qb in QB.items():
            for kc,qc in QC.items():
                R=solve(QA['a0'],qb,qc)
                if R is None: continue
                M=[A[0]+B[0]*R,A[1]+B[1]*R]
                k=(kb,kc); c=cnt.setdefault(k,[0,0]); c[0]+=R==o[2]; c[1]+=(R==o[2] and M[0]==o[1][0] and M[1]==o[1][1])
    return cnt
if __name__=="__main__":
    c=run(S['eq'],0)
    print('eq', sorted(set((k[1],tuple(v)) for k,v in c.items())))
    for mode in ('r1','r2','r3'):
        for rh in range(10):
            c=run(S[mode],rh)
            best=sorted(c.items(),key=lambda kv:-kv[1][1])[:3]
            print(mode,rh,best)
