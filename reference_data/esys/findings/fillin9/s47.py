"""X line du=0, u!=0 (fillin7 du0u set): transplant on disc 1 / disc 2, qb forms"""
import pickle, math, collections
cases = pickle.load(open('/tmp/f7/du0u.pkl','rb'))
st=collections.Counter()
for cs in cases:
    u1, v1, u2, v2, r1, r2, o = cs[:7]
    ok,x,y,r = o
    if not ok: continue
    n1=u1*u1+v1*v1; n2=u2*u2+v2*v2
    e0=0.5*(((n2-n1)-r2*r2)+r1*r1); kk=(v2-v1)-(r1-r2); du=u2-u1
    Y0=e0/kk; Y1=-du/kk
    st['n']+=1
    for disc,(uu,v,rr,nn) in ((1,(u1,v1,r1,n1)),(2,(u2,v2,r2,n2))):
        S=Y0+rr; W=(-uu,Y0-v); R1=Y1
        qa=(1.0+Y1*Y1)-R1*R1
        qb=2*(W[0]*1.0+W[1]*Y1)-2*S*R1
        qc=(Y0*Y0+(nn-2*(uu*0.0+v*Y0)))-S*S
        d=qb*qb-4*qa*qc
        if d<0: continue
        s=math.sqrt(d); xs=[(-qb-s)/(2*qa),(-qb+s)/(2*qa)]
        st['d%d x in roots'%disc]+= x in xs
        st['d%d x first'%disc]+= x==xs[0]
for k in sorted(st): print(k, st[k])
