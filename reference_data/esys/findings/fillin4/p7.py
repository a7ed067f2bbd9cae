import pickle, math
cases=pickle.load(open('c1.pkl','rb'))
cnt={}
for p1,p2,r1,r2,o in cases:
    u1,v1,u2,v2=p1[0],p1[1],p2[0],p2[1]; r=o[2]; x=o[1][0]
    c={}
    for i,(u,v,rr) in enumerate(((u1,v1,r1),(u2,v2,r2))):
        k=v+rr
        c['a%d'%i]=((x-u)**2+v*v-rr*rr)/(2*k)
        c['b%d'%i]=((x-u)*(x-u)+(v*v-rr*rr))/(2*k)
        c['c%d'%i]=(x*x-2*u*x+(u*u+v*v-rr*rr))/(2*k)
        c['d%d'%i]=((x-u)**2+(v-rr)*(v+rr))/(2*k)
        c['e%d'%i]=((x-u)**2/(2*k)+(v-rr)/2)
        c['f%d'%i]=0.5*((x-u)**2/k+(v-rr))
    for kk,vv in c.items(): cnt[kk]=cnt.get(kk,0)+(vv==r)
print(len(cases),cnt)
