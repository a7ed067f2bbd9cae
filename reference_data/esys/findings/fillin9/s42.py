"""X line: root forms (direct / Vieta / stable), chosen root, per D; x match counts and per-case union"""
import pickle, collections, math
D = pickle.load(open('/tmp/f9/yex.pkl','rb'))
st=collections.Counter()
for (cl,yc), L in D.items():
    if cl=='ab': continue
    for c, res in L[:1500]:
        u1, v1, u2, v2, r1, r2, X, R, o = c
        for disc in (1,2):
            P1=(u1,v1); P2=(u2,v2)
            a=(P2[0]-P1[0],P2[1]-P1[1]); n1=P1[0]**2+P1[1]**2; n2=P2[0]**2+P2[1]**2
            e0=0.5*(((n2-n1)-r2*r2)+r1*r1); e1=r1-r2; Ax=a[0]; Ay=a[1]-e1
            Y0=e0/Ay; Y1=-Ax/Ay
            P,rq,nq=(P2,r2,n2) if disc==2 else (P1,r1,n1)
            W=(-P[0],Y0-P[1]); S=Y0+rq
            qa=(1.0+Y1*Y1)-Y1*Y1; qb=2*(W[0]+W[1]*Y1)-2*S*Y1; qc=(Y0*Y0+(nq-2*(P[1]*Y0)))-S*S
            d=qb*qb-4*qa*qc
            if d<0: continue
            s=math.sqrt(d)
            xm=(-qb-s)/(2*qa); xp=(-qb+s)/(2*qa)
            forms={'xm':xm,'xp':xp,'vm':qc/(qa*xp) if xp else None,'vp':qc/(qa*xm) if xm else None,'wm':2*qc/(-qb+s) if -qb+s else None,'wp':2*qc/(-qb-s) if -qb-s else None,
                   'sm':-qb/qa-xp,'sp':-qb/qa-xm}
            for sg in (1.0,-1.0):
                ol=res['X',sg]
                if not ol[0]: continue
                k='%s d%d D%+d '%(cl,disc,sg); st[k+'n']+=1
                hit=[f for f,v in forms.items() if v==ol[1][0]]
                for f in hit: st[k+f]+=1
                st[k+'any']+=bool(hit)
for k in sorted(st): print(k, st[k])
