"""X line: r from r-quadratic obtained by substituting x = (r - Y0)/Y1 into the x-quadratic (times Y1^2); several forms"""
import pickle, collections, math
D = pickle.load(open('/tmp/f9/yex.pkl','rb'))
st=collections.Counter()
def roots(A,B,C):
    d=B*B-4*A*C
    if not d>=0: return []
    s=math.sqrt(d); return [(-B-s)/(2*A),(-B+s)/(2*A)]
for (cl,yc), L in D.items():
    if cl=='ab': continue
    for c, res in L[:1500]:
        u1, v1, u2, v2, r1, r2, X, R, o = c
        P1=(u1,v1); P2=(u2,v2)
        a=(P2[0]-P1[0],P2[1]-P1[1]); n1=P1[0]**2+P1[1]**2; n2=P2[0]**2+P2[1]**2
        e0=0.5*(((n2-n1)-r2*r2)+r1*r1); e1=r1-r2; Ax=a[0]; Ay=a[1]-e1
        Y0=e0/Ay; Y1=-Ax/Ay
        W=(-P2[0],Y0-P2[1]); S=Y0+r2
        qa=(1.0+Y1*Y1)-Y1*Y1; qb=2*(W[0]+W[1]*Y1)-2*S*Y1; qc=(Y0*Y0+(n2-2*(P2[1]*Y0)))-S*S
        cands=[]
        for A,B,C in ((qa, qb*Y1-2*qa*Y0, (qa*(Y0*Y0)-qb*Y1*Y0)+qc*(Y1*Y1)),
                      (qa, qb*Y1-2*qa*Y0, qa*(Y0*Y0)-(qb*Y1*Y0-qc*(Y1*Y1))),
                      (qa, qb*Y1-2*(qa*Y0), (qa*Y0-qb*Y1)*Y0+qc*(Y1*Y1))):
            cands+=roots(A,B,C)
        # w = r - Y0 = Y1*x: qa w^2 + qb Y1 w + qc Y1^2
        for B,C in ((qb*Y1,qc*(Y1*Y1)),(qb*Y1,(qc*Y1)*Y1)):
            cands+=[Y0+w for w in roots(qa,B,C)]
        for sg in (1.0,-1.0):
            ol=res['X',sg]
            if not ol[0]: continue
            k=cl+' '; st[k+'n']+=1; st[k+'r in cands']+= ol[2] in cands
            xs=roots(qa,qb,qc); st[k+'x in xroots']+= ol[1][0] in xs
for k in sorted(st): print(k, st[k])
