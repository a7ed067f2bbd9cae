"""X line general: disc-1/disc-2 transplant relative to O = -sigma*c*e_x, c candidates; score x and r, both D"""
import pickle, math, collections
D = pickle.load(open('/tmp/f9/yex.pkl','rb'))
def T(u1,v1,u2,v2,r1,r2,disc):
    n1=u1*u1+v1*v1; n2=u2*u2+v2*v2
    e0=0.5*(((n2-n1)-r2*r2)+r1*r1); kk=(v2-v1)-(r1-r2); du=u2-u1
    if kk==0: return None
    Y0=e0/kk; Y1=-du/kk
    uu,v,rr,nn=(u1,v1,r1,n1) if disc==1 else (u2,v2,r2,n2)
    S=Y0+rr; W=(-uu,Y0-v)
    qa=(1.0+Y1*Y1)-Y1*Y1; qb=2*(W[0]+W[1]*Y1)-2*S*Y1; qc=(Y0*Y0+(nn-2*(v*Y0)))-S*S
    d=qb*qb-4*qa*qc
    if not d>=0: return None
    s=math.sqrt(d); xs=[(-qb-s)/(2*qa),(-qb+s)/(2*qa)]
    best=None
    for x in xs:
        r=Y0+Y1*x
        if r>0 and (best is None or r<best[1]): best=(x,r)
    if best is None: return None
    x=best[0]; return x, Y0+Y1*x
st=collections.Counter()
for (cl,yc), L in D.items():
    if cl=='ab': continue
    for c, res in L[:700]:
        u1, v1, u2, v2, r1, r2, X, R, o = c
        cs={'0':0.0,'4|u1|':4*abs(u1),'4|u2|':4*abs(u2),'2(|u1|+|u2|)':2*(abs(u1)+abs(u2)),'2|u1+u2|':2*abs(u1+u2),'4max':4*max(abs(u1),abs(u2)),
            '4|du|':4*abs(u2-u1)}
        for sg in (1.0,-1.0):
            ol=res['X',sg]
            if not ol[0]: continue
            st[cl+' n']+=1
            for nm,cv in cs.items():
                for disc in (1,2):
                    O=-sg*cv; t=T(u1-O,v1,u2-O,v2,r1,r2,disc)
                    if t is None: continue
                    st['%s %s d%d x'%(cl,nm,disc)]+= O+t[0]==ol[1][0]
                    st['%s %s d%d r'%(cl,nm,disc)]+= t[1]==ol[2]
for k in sorted(st): print(k, st[k])
