# unequal radii: quadratic-coefficient and centre variants (rhs choice irrelevant on the coarse ucp set)
import pickle, math, itertools, sys
def solve(qa,qb,qc):
    d=qb*qb-4.0*qa*qc
    if d<0: return None
    s=math.sqrt(d); rts=[x for x in ((-qb-s)/(2.0*qa),(-qb+s)/(2.0*qa)) if x>0]
    return min(rts) if rts else None
def rhs(nj,n1,rj,r1,v):
    if v==0: return 0.5*((nj-n1)-(rj*rj-r1*r1))
    if v==3: return 0.5*((nj-rj*rj)-(n1-r1*r1))
    if v==5: return 0.5*(nj-n1)+0.5*(r1*r1-rj*rj)
    if v==4: return 0.5*((nj-n1)-(rj-r1)*(rj+r1))
def parts(P,rs,v=0):
    (x1,y1),(x2,y2),(x3,y3)=P; r1,r2,r3=rs
    n=[x*x+y*y for x,y in P]
    ax,ay,cx,cy=x2-x1,y2-y1,x3-x1,y3-y1
    e0=rhs(n[1],n[0],r2,r1,v); f0=rhs(n[2],n[0],r3,r1,v); e1=r1-r2; f1=r1-r3
    D=ax*cy-ay*cx
    return dict(n=n,D=D,DD=D*D,N0=(e0*cy-ay*f0,ax*f0-e0*cx),N1=(e1*cy-ay*f1,ax*f1-e1*cx),p3=P[2],r3=r3,r1=r1,p1=P[0])
def dot(a,b): return a[0]*b[0]+a[1]*b[1]
QB={
 'b0':lambda q:2.0*dot(q['N0'],q['N1'])/q['DD']-2.0*dot(q['p3'],q['N1'])/q['D']-2.0*q['r3'],
 'b1':lambda q:2.0*dot(q['N0'],q['N1'])/q['DD']+(-2.0*dot(q['p3'],q['N1'])/q['D']-2.0*q['r3']),
 'b2':lambda q:2.0*dot(q['N0'],q['N1'])/q['DD']-(2.0*dot(q['p3'],q['N1'])/q['D']+2.0*q['r3']),
 'b3':lambda q:(2.0*dot(q['N0'],q['N1'])/q['DD']-2.0*q['r3'])-2.0*dot(q['p3'],q['N1'])/q['D'],
 'b5':lambda q:2.0*(dot(q['N0'],q['N1'])/q['DD'])-2.0*(dot(q['p3'],q['N1'])/q['D'])-2.0*q['r3'],
 'b6':lambda q:(2.0*dot(q['N0'],q['N1'])-2.0*q['D']*dot(q['p3'],q['N1']))/q['DD']-2.0*q['r3'],
}
QA={'a0':lambda q:dot(q['N1'],q['N1'])/q['DD']-1.0,
    'a1':lambda q:(dot(q['N1'],q['N1'])-q['DD'])/q['DD']}
QC={'c0':lambda q:dot(q['N0'],q['N0'])/q['DD']+(q['n'][2]-2.0*dot(q['p3'],q['N0'])/q['D'])-q['r3']*q['r3']}
MV={'m0':lambda q,R:tuple((q['N0'][i]+q['N1'][i]*R)/q['D'] for i in range(2)),
    'm1':lambda q,R:tuple(q['N0'][i]/q['D']+q['N1'][i]/q['D']*R for i in range(2)),
    'm2':lambda q,R:tuple(q['N0'][i]/q['D']+q['N1'][i]*R/q['D'] for i in range(2)),
    'm3':lambda q,R:tuple(q['N0'][i]/q['D']+R*q['N1'][i]/q['D'] for i in range(2))}
if __name__=="__main__":
    sets=pickle.load(open('ucp.pkl','rb'))
    v=int(sys.argv[1]) if len(sys.argv)>1 else 0
    for T,cs in sets.items():
        res={}
        for P,rs,o in cs:
            q=parts(P,rs,v)
            for (an,af),(bn,bf),(cn,cf) in itertools.product(QA.items(),QB.items(),QC.items()):
                R=solve(af(q),bf(q),cf(q))
                d=res.setdefault((an,bn,cn),[0]+[0]*len(MV))
                if R is None: continue
                d[0]+=R==o[2]
                for i,(mn,mf) in enumerate(MV.items()):
                    M=mf(q,R); d[i+1]+=(R==o[2] and M==tuple(o[1][:2]))
        for k,d in sorted(res.items(),key=lambda kv:-kv[1][0]): print(T,k,'r',d[0],'r+M',d[1:],len(cs))
