"""X line du=0 u!=0, disc 1: brute-force qc / d / root forms"""
import pickle, math, collections, itertools
cases = pickle.load(open('/tmp/f7/du0u.pkl','rb'))
st=collections.Counter(); N=0
for cs in cases:
    u1, v1, u2, v2, r1, r2, o, o0 = cs
    ok,x,y,r = o
    N+=1
    n1=u1*u1+v1*v1; n2=u2*u2+v2*v2
    e0=0.5*(((n2-n1)-r2*r2)+r1*r1); kk=(v2-v1)-(r1-r2)
    Y0=e0/kk; S=Y0+r1
    qcs={'T':(Y0*Y0+(n1-2*(v1*Y0)))-S*S, 'T2':(Y0*Y0+(n1-2*v1*Y0))-S*S, 'W':(u1*u1+(Y0-v1)*(Y0-v1))-S*S,
         'T3':((Y0*Y0+n1)-2*(v1*Y0))-S*S, 'T4':(Y0*Y0-S*S)+(n1-2*(v1*Y0)), 'T5':Y0*Y0+((n1-2*(v1*Y0))-S*S),
         'T6':(n1+(Y0*Y0-2*(v1*Y0)))-S*S, 'T7':(Y0*Y0+(n1-(v1*Y0+v1*Y0)))-S*S,
         'F':(u1*u1)+((Y0-v1)*(Y0-v1)-S*S), 'G':u1*u1+((Y0-v1)-S)*((Y0-v1)+S), 'H':u1*u1-(S-(Y0-v1))*(S+(Y0-v1))}
    qb=2*(-u1)-0.0
    for (qn,qc) in qcs.items():
        ds={'a':qb*qb-4*qc,'b':4*(u1*u1-qc),'c':qb*qb-4*1.0*qc}
        for dn,d in ds.items():
            if d<0: continue
            s=math.sqrt(d)
            roots={'std':(-qb-s)/2,'std2':(-qb-s)/(2*1.0),'half':(-qb/2)-s/2,'h2':u1-math.sqrt(d/4) if d>=0 else None,
                   'h3':u1-math.sqrt(u1*u1-qc) if u1*u1-qc>=0 else None}
            for rn,xv in roots.items():
                st[(qn,dn,rn)]+= xv==x
for k,v in sorted(st.items(), key=lambda t:-t[1])[:15]: print(k,v,'/',N)
