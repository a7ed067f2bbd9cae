# equal radii: candidate forms of the quadratic's constant term (B = 0), std root formula
import pickle, math
S=pickle.load(open('eqT.pkl','rb'))
def root(qa,qb,qc):
    d=qb*qb-4.0*qa*qc
    if d<0: return None
    s=math.sqrt(d); rts=[x for x in ((-qb-s)/(2.0*qa),(-qb+s)/(2.0*qa)) if x>0]
    return min(rts) if rts else None
def pre(P,r):
    p1,p2,p3=P
    n=[p[0]*p[0]+p[1]*p[1] for p in P]
    ax,ay=p2[0]-p1[0],p2[1]-p1[1]; cx,cy=p3[0]-p1[0],p3[1]-p1[1]
    e=0.5*(n[1]-n[0]); f=0.5*(n[2]-n[0])
    det=ax*cy-ay*cx
    Nx=e*cy-ay*f; Ny=ax*f-e*cx
    return dict(n=n,ax=ax,ay=ay,cx=cx,cy=cy,e=e,f=f,det=det,Nx=Nx,Ny=Ny,A0=Nx/det,A1=Ny/det)
C={}
def cand(name):
    def d(fn): C[name]=fn; return fn
    return d
for k in range(3):
    def mk(k):
        @cand('fact%d'%k)
        def _(P,r,q):
            x,y=P[k]; A0,A1=q['A0'],q['A1']
            return root(-1.0,-2.0*r,A0*(A0-2.0*x)+A1*(A1-2.0*y)+(q['n'][k]-r*r))
        @cand('fact2_%d'%k)
        def _(P,r,q):
            x,y=P[k]; A0,A1=q['A0'],q['A1']
            return root(-1.0,-2.0*r,(A0*(A0-2.0*x)+A1*(A1-2.0*y)+q['n'][k])-r*r)
        @cand('fact3_%d'%k)
        def _(P,r,q):
            x,y=P[k]; A0,A1=q['A0'],q['A1']
            return root(-1.0,-2.0*r,(A0*(A0-2.0*x)+(A1*(A1-2.0*y)+q['n'][k]))-r*r)
        @cand('scaled%d'%k)
        def _(P,r,q):
            x,y=P[k]; D=q['det']; Nx,Ny=q['Nx'],q['Ny']
            qc=Nx*Nx+Ny*Ny-2.0*D*(x*Nx+y*Ny)+D*D*(q['n'][k]-r*r)
            return root(-D*D,-2.0*r*D*D,qc)
        @cand('scaledrel%d'%k)
        def _(P,r,q):
            x,y=P[k]; D=q['det']; Nx,Ny=q['Nx'],q['Ny']
            u=Nx-D*x; v=Ny-D*y
            return root(-D*D,-2.0*r*D*D,u*u+v*v-D*D*r*r)
        @cand('scaledrel2_%d'%k)
        def _(P,r,q):
            x,y=P[k]; D=q['det']; Nx,Ny=q['Nx'],q['Ny']
            u=Nx-D*x; v=Ny-D*y
            return root(-(D*D),-2.0*r*(D*D),u*u+v*v-(D*D)*(r*r))
    mk(k)
if __name__=="__main__":
  res={}
  for T,cs in S.items():
      for nm,fn in C.items():
          m=0
          for P,r,o in cs:
              q=pre(P,r); R=fn(P,r,q)
              m+=R==o[2]
          res.setdefault(nm,[]).append(m)
  for nm,v in sorted(res.items(),key=lambda kv:-sum(kv[1])): print(nm,v)
