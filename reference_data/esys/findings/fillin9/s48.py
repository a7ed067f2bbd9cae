"""X line du=0, u!=0: forms for x (disc 1)"""
import pickle, math, collections
cases = pickle.load(open('/tmp/f7/du0u.pkl','rb'))
st=collections.Counter()
for cs in cases:
    u1, v1, u2, v2, r1, r2, o, o0 = cs
    ok,x,y,r = o
    if not ok: continue
    n1=u1*u1+v1*v1; n2=u2*u2+v2*v2
    e0=0.5*(((n2-n1)-r2*r2)+r1*r1); kk=(v2-v1)-(r1-r2)
    Y0=e0/kk; S=Y0+r1
    st['n']+=1; st['r==Y0']+=r==Y0
    qc0=(Y0*Y0+(v1*v1-2*(v1*Y0)))-S*S; x0=-math.sqrt(-4*qc0)/2
    fs={}
    fs['u+x0']=u1+x0; fs['u+x0lib']=u1+o0[1]
    for nm,qc in (('T',(Y0*Y0+(n1-2*(v1*Y0)))-S*S),('Tb',(Y0*Y0+(n1-2*(u1*0.0+v1*Y0)))-S*S)):
        qb=-2*u1
        for dn,d in (('a',qb*qb-4*qc),('b',qb*qb-4*1.0*qc)):
            if d<0: continue
            s=math.sqrt(d); fs[nm+dn+'-']=(-qb-s)/2; fs[nm+dn+'+']=(-qb+s)/2
    # relative to disc 1: z^2 = -qc0 ; x = u1 - sqrt
    for f,v in fs.items(): st[f]+= v==x
for k in sorted(st): print(k, st[k])
