import pickle, math
cases=pickle.load(open('c1.pkl','rb'))
cnt={}
def add(k,v): cnt[k]=cnt.get(k,0)+bool(v)
for p1,p2,r1,r2,o in cases:
    u1,v1,u2,v2=p1[0],p1[1],p2[0],p2[1]; R=o[2]; X=o[1][0]
    n1=u1*u1+v1*v1; n2=u2*u2+v2*v2
    k1=v1+r1;k2=v2+r2;c1=n1-r1*r1;c2=n2-r2*r2
    h=c2-c1; ax=u2-u1; kk=k2-k1
    if kk==0 or ax==0: continue
    e0=0.5*((n2-(r2*r2-r1*r1))-n1); e1=r1-r2; ay=v2-v1; kq=ay-e1
    add('r1',R==(h-2*ax*X)/(2*kk))
    add('r2',R==h/(2*kk)-(ax/kk)*X)
    add('r3',R==e0/kq-ax/kq*X)
    add('r4',R==e0/kq+(-ax/kq)*X)
    add('r5',R==(e0-ax*X)/kq)
    add('r6',R==h/(2*kk)+(-2*ax/(2*kk))*X)
    add('r7',R==(h/2-ax*X)/kk)
    add('x1',X==(h-2*kk*R)/(2*ax))
    add('x2',X==(e0-kq*R)/ax)
    add('x3',X==e0/ax-kq/ax*R)
    add('x4',X==e0/ax-kq*R/ax)
    add('x5',X==h/(2*ax)-(kk/ax)*R)
    add('x6',X==e0/ax+(e1-ay)*R/ax)
    add('x7',X==e0/ax+(e1-ay)/ax*R)
print(cnt)
