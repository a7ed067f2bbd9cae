import pickle, math
out=pickle.load(open('c0.pkl','rb'))
cx={};cr={}
def add(d,k,v,t): d[k]=d.get(k,0)+(v==t)
for p1,p2,r1,r2,eps,o,o2 in out:
    u1,v1,u2,v2=p1[0],p1[1],p2[0],p2[1]; X=o[1][0]; R=o[2]
    n1=u1*u1+v1*v1; n2=u2*u2+v2*v2
    xs={}
    xs['a']=((n2-(r2*r2-r1*r1))-n1)*0.5/(u2-u1)
    xs['b']=0.5*((n2-(r2*r2-r1*r1))-n1)/(u2-u1)
    xs['c']=((n2-r2*r2)-(n1-r1*r1))/(2*(u2-u1))
    xs['d']=(n2-n1-(r2*r2-r1*r1))/(2*(u2-u1))
    xs['e']=((u2*u2-u1*u1)+(v2*v2-v1*v1)-(r2*r2-r1*r1))/(2*(u2-u1))
    xs['f']=(u1+u2)/2+((v2*v2-v1*v1)-(r2*r2-r1*r1))/(2*(u2-u1))
    for k,v in xs.items(): add(cx,k,v,X)
    x=X
    for i,(u,v,rr) in enumerate(((u1,v1,r1),(u2,v2,r2))):
        k=v+rr
        rs={}
        rs['a']=((x-u)**2+v*v-rr*rr)/(2*k)
        rs['c']=(x*x-2*u*x+(u*u+v*v-rr*rr))/(2*k)
        rs['d']=((x-u)**2+(v-rr)*(v+rr))/(2*k)
        rs['e']=((x-u)**2/(2*k)+(v-rr)/2)
        rs['g']=((x-u)*(x-u)+v*v-rr*rr)/(2*v+2*rr)
        rs['h']=((x-u)*(x-u)+(v*v-rr*rr))/(2*v+2*rr)
        rs['i']=((x-u)*(x-u)+v*v-rr*rr)/(2*(v+rr))
        rs['j']=((x-u)*(x-u)+v*v-rr*rr)/2/(v+rr)
        rs['k']=0.5*((x-u)*(x-u)+v*v-rr*rr)/(v+rr)
        for kk,vv in rs.items(): add(cr,kk+str(i),vv,R)
print(len(out),cx);print(cr)
