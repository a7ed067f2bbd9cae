"""X line du=0,u=0 (fillin7 du0u0 set): transplant quadratic forms per disc, and other qc associations"""
import pickle, math, collections
cases = pickle.load(open('/tmp/f7/du0u0.pkl','rb'))
st=collections.Counter()
for u, v1, _, v2, r1, r2, o in cases:
    ok,x,y,r = o
    n1=v1*v1; n2=v2*v2
    e0=0.5*(((n2-n1)-r2*r2)+r1*r1); kk=(v2-v1)-(r1-r2)
    Y0=e0/kk
    st['n']+=1; st['r==Y0']+= r==Y0
    for disc,(v,rr,nn) in ((1,(v1,r1,n1)),(2,(v2,r2,n2))):
        S=Y0+rr
        qcs={'T':(Y0*Y0+(nn-2*(v*Y0)))-S*S,'W':(Y0-v)*(Y0-v)-S*S,'T2':((Y0*Y0-2*(v*Y0))+nn)-S*S,'T3':Y0*Y0+((nn-2*(v*Y0))-S*S)}
        for nm,qc in qcs.items():
            # qb = 0, qa = 1: d = -4qc ; x = (-0 - sqrt(d))/2
            d=0.0*0.0-4*1.0*qc
            if d<0: continue
            xs=(-0.0-math.sqrt(d))/(2*1.0)
            st['d%d %s'%(disc,nm)]+= xs==x
        st['d%d fillin7 sq'%disc]+= -math.sqrt((r+rr)*(r+rr)-(r-v)*(r-v))==x
for k in sorted(st): print(k, st[k])
