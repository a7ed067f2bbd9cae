import pickle, math, itertools
L=pickle.load(open('cdu0.pkl','rb'))
sq=math.sqrt
cnt={}
def add(k,v): cnt[k]=cnt.get(k,0)+bool(v)
for p1,p2,r1,r2,o in L:
    u1,v1,u2,v2=p1[0],p1[1],p2[0],p2[1]; X=o[1][0]
    n1=u1*u1+v1*v1; n2=u2*u2+v2*v2
    k1=v1+r1;k2=v2+r2;c1=n1-r1*r1;c2=n2-r2*r2
    h=c2-c1; ax=u2-u1; kk=k2-k1
    e0=0.5*((n2-(r2*r2-r1*r1))-n1); e1=r1-r2; ay=v2-v1
    forms={}
    forms['1']=(kk,-2*u1*kk+2*k1*ax,kk*c1-k1*h)
    forms['2']=(kk,-2*u2*kk+2*k2*ax,kk*c2-k2*h)
    kq=ay-e1
    # r = g + d x
    g=e0/kq; d=-ax/kq
    for i,(u,v,rr) in enumerate(((u1,v1,r1),(u2,v2,r2))):
        forms['g%d'%i]=(1.0,-2*u-2*d*(v+rr),u*u+v*v-rr*rr-2*g*(v+rr))
        forms['h%d'%i]=(1.0+d*d-d*d,2*(-u+(g-v)*d)-2*d*(g+rr),u*u+(g-v)*(g-v)-(g+rr)*(g+rr))
        forms['i%d'%i]=(1.0,2*(-u+(g-v)*d)-2*d*(g+rr),(u*u+(g-v)*(g-v))-(g+rr)*(g+rr))
        forms['j%d'%i]=(1.0,2*(d*(g-v)-u)-2*d*(g+rr),(u*u+(g-v)*(g-v))-(g+rr)*(g+rr))
        forms['k%d'%i]=(1.0,-2.0*u+2*d*(g-v)-2*d*(g+rr),u*u+((g-v)*(g-v)-(g+rr)*(g+rr)))
    for k,(A,B,C) in forms.items():
        D=B*B-4*A*C
        if D<0: continue
        s=sq(D)
        add(k+'m',X==(-B-s)/(2*A)); add(k+'p',X==(-B+s)/(2*A))
        add(k+'M',X==min((-B-s)/(2*A),(-B+s)/(2*A)))
        p=B/A;q=C/A
        add(k+'n',X==-p/2-sq(max(0,p*p/4-q)))
print(cnt)
