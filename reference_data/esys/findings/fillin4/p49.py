import pickle, math, itertools
L=pickle.load(open('cdu0.pkl','rb'))
sq=math.sqrt
cnt={}
for p1,p2,r1,r2,o in L:
    u=p1[0]; v1,v2=p1[1],p2[1]; X=o[1][0]
    k1=v1+r1;k2=v2+r2; kk=k2-k1
    n1=u*u+v1*v1; n2=u*u+v2*v2; c1=n1-r1*r1; c2=n2-r2*r2
    e0=0.5*((n2-(r2*r2-r1*r1))-n1)
    rf={'R':o[2],'a':(c2-c1)/(2*kk),'b':e0/kk,'c':e0/(v2-v1-(r1-r2)),'d':(c2-c1)/2/kk,'e':0.5*(c2-c1)/kk}
    for rk,R in rf.items():
      for i,(v,rr,k,c,nn) in enumerate(((v1,r1,k1,c1,n1),(v2,r2,k2,c2,n2))):
        Cs={'A':c-2*k*R,'B':u*u+(R-v)**2-(R+rr)**2,'C':(u*u+(R-v)*(R-v))-(R+rr)*(R+rr),'D':nn-2*v*R-(R+rr)**2+R*R,
            'E':u*u+((R-v)**2-(R+rr)**2),'F':(nn-2*v*R+R*R)-(R+rr)**2,'G':nn-2*(v*R)+R*R-(R+rr)**2,'H':(nn-2*(v*R))-(rr*rr+2*rr*R),
            'I':nn-(2*R*(v+rr)+rr*rr),'J':(nn-rr*rr)-2*R*k,'K':nn-rr*rr-2*R*k,'L':u*u+(v*v-rr*rr)-2*k*R,'M':u*u-(2*k*R-(v*v-rr*rr))}
        for ck,C in Cs.items():
            for wv in range(3):
                if wv==0: d=4*u*u-4*C; x=(2*u-sq(d))/2 if d>=0 else None
                elif wv==1: d=u*u-C; x=u-sq(d) if d>=0 else None
                else: d=(-2*u)**2-4*1.0*C; x=(-(-2*u)-sq(d))/(2*1.0) if d>=0 else None
                key=rk+str(i)+ck+str(wv)
                cnt[key]=cnt.get(key,0)+(x==X)
best=sorted(cnt.items(),key=lambda t:-t[1])[:10]; print(best)
