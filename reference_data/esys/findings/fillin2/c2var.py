import math, pickle, itertools, sys
T1,T2=pickle.load(open('d2b.pkl','rb'))
from vec import load
G=[]
for kind,inp,ok,out in load('fillin2d'):
    if ok: G.append((inp[0:2],inp[3:5],inp[6:8],inp[9:12],(1,(out[0],out[1],0.0),out[3])))
def cand(p1,p2,p3,rs,V):
    rh,qf,root,fin=V
    P=[p1,p2,p3]; r1=rs[0]
    a,b=p2[0]-p1[0],p2[1]-p1[1]; c,d=p3[0]-p1[0],p3[1]-p1[1]
    n=[x[0]*x[0]+x[1]*x[1] for x in P]
    def R(j):
        if rh==0: return 0.5*((n[j]-n[0])-(rs[j]*rs[j]-r1*r1)), r1-rs[j]
        if rh==1: return 0.5*((n[j]-n[0])+(r1*r1-rs[j]*rs[j])), r1-rs[j]
        if rh==2: return 0.5*(n[j]-n[0]-rs[j]*rs[j]+r1*r1), r1-rs[j]
        if rh==3: return 0.5*(n[j]-n[0]+r1*r1-rs[j]*rs[j]), r1-rs[j]
        if rh==4: return 0.5*((n[j]-rs[j]*rs[j])-(n[0]-r1*r1)), r1-rs[j]
        if rh==5: return 0.5*(n[j]-n[0])-0.5*(rs[j]*rs[j]-r1*r1), r1-rs[j]
        if rh==6: return 0.5*((n[j]-n[0])-(rs[j]-r1)*(rs[j]+r1)), r1-rs[j]
        if rh==7: return 0.5*(n[j]-n[0]) + 0.5*(r1*r1-rs[j]*rs[j]), r1-rs[j]
        if rh==8: return 0.5*(n[j]-n[0]) - 0.5*(rs[j]*rs[j]) + 0.5*(r1*r1), r1-rs[j]
    e0,e1=R(1); f0,f1=R(2)
    det=a*d-b*c
    A=[(e0*d-b*f0)/det,(a*f0-e0*c)/det]; B=[(e1*d-b*f1)/det,(a*f1-e1*c)/det]
    if qf==0:
        u=[A[0]-p1[0],A[1]-p1[1]]
        qa=B[0]*B[0]+B[1]*B[1]-1.0; qb=2.0*(u[0]*B[0]+u[1]*B[1]-r1); qc=u[0]*u[0]+u[1]*u[1]-r1*r1
    elif qf==1:
        u=[A[0]-p1[0],A[1]-p1[1]]
        qa=B[0]*B[0]+B[1]*B[1]-1.0; qb=2.0*(u[0]*B[0]+u[1]*B[1])-2.0*r1; qc=u[0]*u[0]+u[1]*u[1]-r1*r1
    elif qf==2:  # expanded absolute
        qa=B[0]*B[0]+B[1]*B[1]-1.0
        qb=2.0*(A[0]*B[0]+A[1]*B[1]-p1[0]*B[0]-p1[1]*B[1]-r1)
        qc=A[0]*A[0]+A[1]*A[1]-2.0*(A[0]*p1[0]+A[1]*p1[1])+n[0]-r1*r1
    elif qf==3:
        u=[A[0]-p1[0],A[1]-p1[1]]
        qa=B[0]*B[0]+B[1]*B[1]-1.0; qb=2.0*(u[0]*B[0]+u[1]*B[1]-r1); qc=(u[0]*u[0]+u[1]*u[1])-r1*r1
        qb=2.0*u[0]*B[0]+2.0*u[1]*B[1]-2.0*r1
    elif qf==4:
        u=[p1[0]-A[0],p1[1]-A[1]]
        qa=B[0]*B[0]+B[1]*B[1]-1.0; qb=-2.0*(u[0]*B[0]+u[1]*B[1])-2.0*r1; qc=u[0]*u[0]+u[1]*u[1]-r1*r1
    elif qf==5:
        u=[A[0]-p1[0],A[1]-p1[1]]
        qa=B[0]*B[0]+B[1]*B[1]-1.0; qb=2.0*(u[0]*B[0]+u[1]*B[1]-r1); qc=u[0]*u[0]+(u[1]*u[1]-r1*r1)
    elif qf==6:
        u=[A[0]-p1[0],A[1]-p1[1]]
        qa=1.0-(B[0]*B[0]+B[1]*B[1]); qb=2.0*(r1-(u[0]*B[0]+u[1]*B[1])); qc=r1*r1-(u[0]*u[0]+u[1]*u[1])
    disc=qb*qb-4*qa*qc
    if disc<0: return None
    s=math.sqrt(disc)
    if root==0: rts=[(-qb-s)/(2*qa),(-qb+s)/(2*qa)]
    elif root==1: rts=[(-qb-s)/2/qa,(-qb+s)/2/qa]
    elif root==2: rts=[(-qb-s)*(0.5/qa),(-qb+s)*(0.5/qa)]
    elif root==3: rts=[-(qb+s)/(2*qa),(s-qb)/(2*qa)]
    rts=[x for x in rts if x>0]
    if not rts: return None
    Rr=min(rts)
    if fin==0: M=[A[0]+B[0]*Rr,A[1]+B[1]*Rr]
    else: M=[A[0]+Rr*B[0],A[1]+Rr*B[1]]
    return [M[0],M[1],Rr]
def score(T,V):
    m=[0,0]
    for p1,p2,p3,rs,o in T:
        try: x=cand(p1,p2,p3,rs,V)
        except ZeroDivisionError: x=None
        if x is None: continue
        m[0]+=x[2]==o[2]; m[1]+=(x[0]==o[1][0] and x[1]==o[1][1] and x[2]==o[2])
    return m
def main():
  res=[]
  for V in itertools.product(range(9),range(7),range(4),range(1)):
      res.append((score(T1,V),score(T2,V),score(G,V),V))
  res.sort(key=lambda t:-(t[0][1]+t[1][1]+t[2][1]))
  for r in res[:15]: print(r)

if __name__=="__main__": main()
