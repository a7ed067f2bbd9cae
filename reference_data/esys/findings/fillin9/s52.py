"""X line du=0 u!=0, disc 1: qc forms that put u1^2 elsewhere; d forms"""
import pickle, math, collections
cases = pickle.load(open('/tmp/f7/du0u.pkl','rb'))
st=collections.Counter(); N=0
for cs in cases:
    u1, v1, u2, v2, r1, r2, o, o0 = cs
    ok,x,y,r = o
    N+=1
    n1=u1*u1+v1*v1; n2=u2*u2+v2*v2
    e0=0.5*(((n2-n1)-r2*r2)+r1*r1); kk=(v2-v1)-(r1-r2)
    Y0=e0/kk; S=Y0+r1
    qc0=(Y0*Y0+(v1*v1-2*(v1*Y0)))-S*S
    qcs={'T':(Y0*Y0+(n1-2*(v1*Y0)))-S*S,'A':u1*u1+qc0,'B':qc0+u1*u1,'C':((Y0*Y0+(v1*v1-2*(v1*Y0)))+u1*u1)-S*S,
         'D':(Y0*Y0+(n1-2*(v1*Y0)))-(S*S), 'E':(u1*u1+Y0*Y0)+(v1*v1-2*v1*Y0)-S*S}
    qb=-2*u1
    for qn,qc in qcs.items():
        for dn,d in (('std',qb*qb-4*qc),('sep',4*(u1*u1)-4*qc),('q',4*(u1*u1-qc))):
            if d<0: continue
            s=math.sqrt(d)
            st[qn+' '+dn]+= (-qb-s)/2==x
print(N); 
for k,v in sorted(st.items(), key=lambda t:-t[1]): print(k,v)
