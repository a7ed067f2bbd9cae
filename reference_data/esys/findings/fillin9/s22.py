"""X line class a: single-intermediate shift that reproduces lib x (transplant, disc 2)"""
import pickle, collections, math
D = pickle.load(open('/tmp/f9/yex.pkl','rb'))
def sh(v,k):
    for _ in range(abs(k)): v = math.nextafter(v, math.inf if k>0 else -math.inf)
    return v
def solve(qa,qb,qc,d=None):
    if d is None: d = qb*qb - 4*qa*qc
    if d<0: return None
    s = math.sqrt(d); xs = [(-qb - s)/(2*qa), (-qb + s)/(2*qa)]
    return xs
st=collections.Counter(); n=0
for (cl,yc), L in D.items():
    if cl!='a': continue
    for c, res in L:
        u1, v1, u2, v2, r1, r2, X, R, o = c
        P1=(u1,v1); P2=(u2,v2)
        a=(P2[0]-P1[0],P2[1]-P1[1]); n1=P1[0]*P1[0]+P1[1]*P1[1]; n2=P2[0]*P2[0]+P2[1]*P2[1]
        e0=0.5*(((n2-n1)-r2*r2)+r1*r1); e1=r1-r2; Ax=a[0]; Ay=a[1]-e1
        Y0=e0/Ay; Y1=-Ax/Ay
        W=(-P2[0],Y0-P2[1]); S=Y0+r2
        qa=(1.0+Y1*Y1)-Y1*Y1; qb=2*(W[0]+W[1]*Y1)-2*S*Y1; qc=(Y0*Y0+(n2-2*(P2[1]*Y0)))-S*S
        for sg in (1.0,-1.0):
            ol=res['X',sg]
            if not ol[0]: continue
            xl=ol[1][0]; ks={}
            for k in range(-6,7):
                for nm in ('qa','qb','d','qc'):
                    J=dict(qa=qa,qb=qb,qc=qc,d=qb*qb-4*qa*qc); J[nm]=sh(J[nm],k)
                    if nm!='d': J['d']=J['qb']*J['qb']-4*J['qa']*J['qc']
                    xs=solve(J['qa'],J['qb'],J['qc'],J['d'])
                    if xs and xl in xs: ks.setdefault(nm,[]).append(k)
            st['n']+=1
            for nm in ks: st[nm]+=1
            st['any']+=bool(ks)
            if n<25 and sg==1: print({k:v for k,v in ks.items()}, 'qa-1 %g Y1 %.3f qb %.3g qc %.3g'%((qa-1)*2**52,Y1,qb,qc)); n+=1
print(st)
