# Sphere2D::FillIn, candidate exact recipe (fillin3.md section 3); compared with every case set
import pickle, math, sys, os
sys.path.insert(0,'../fillin2')
def fillin2d(p1,p2,p3,r1,r2,r3):
    """(ok, (Mx, My), r) in the library's operation order."""
    n1=p1[0]*p1[0]+p1[1]*p1[1]; n2=p2[0]*p2[0]+p2[1]*p2[1]; n3=p3[0]*p3[0]+p3[1]*p3[1]
    ax,ay=p2[0]-p1[0],p2[1]-p1[1]; cx,cy=p3[0]-p1[0],p3[1]-p1[1]
    e0=0.5*((n2-(r2*r2-r1*r1))-n1); f0=0.5*((n3-(r3*r3-r1*r1))-n1)
    e1=r1-r2; f1=r1-r3
    D=ax*cy-ay*cx; DD=D*D
    N0x=e0*cy-ay*f0; N0y=ax*f0-e0*cx
    N1x=e1*cy-ay*f1; N1y=ax*f1-e1*cx
    qa=N1x*N1x/DD+N1y*N1y/DD-1.0
    qb=2.0*(N0x*N1x+N0y*N1y)/DD-2.0*(p3[0]*N1x+p3[1]*N1y)/D-2.0*r3
    qc=(N0x*N0x+N0y*N0y)/DD+(n3-2.0*(p3[0]*N0x+p3[1]*N0y)/D)-r3*r3
    disc=qb*qb-4.0*qa*qc
    if not disc>=0: return False,None,None
    s=math.sqrt(disc)
    rts=[x for x in ((-qb-s)/(2.0*qa),(-qb+s)/(2.0*qa)) if x>0]
    if not rts: return False,None,None
    R=min(rts)
    return True,(N0x/D+N1x*R/D,N0y/D+N1y*R/D),R
if __name__=="__main__":
    from vec import load
    def chk(name,S):
        ok=both=allm=rm=0
        for P,rs,o in S:
            c=fillin2d(P[0],P[1],P[2],*rs)
            ok+=c[0]==bool(o[0])
            if c[0] and o[0]:
                both+=1; rm+=c[2]==o[2]; allm+=(c[2]==o[2] and c[1]==tuple(o[1][:2]))
        print('%-10s ok-agree %d/%d  both ok %d  r bit-equal %d  all bit-equal %d'%(name,ok,len(S),both,rm,allm))
    rows=[]
    for kind,i,ok,o in load('fillin2d'):
        rows.append(([(i[0],i[1]),(i[3],i[4]),(i[6],i[7])],i[9:12],(ok,(o[0],o[1]),o[3]),kind))
    chk('vectors',[r[:3] for r in rows])
    for k in sorted(set(r[3] for r in rows)): chk('  kind '+k,[r[:3] for r in rows if r[3]==k])
    for f in ('eqT.pkl','cp.pkl','pyth.pkl','ucp.pkl','ucr.pkl','upe.pkl','u1.pkl'):
        if not os.path.exists(f): continue
        S=pickle.load(open(f,'rb'))
        groups=S.items() if isinstance(S,dict) else [('',S)]
        for k,cs in groups:
            cs=[(P,rs if isinstance(rs,list) else [rs]*3,o) for P,rs,o in cs]
            chk('%s %s'%(f[:-4],k),cs)
