import pickle, math
out=pickle.load(open('c0.pkl','rb'))
cx={};cr={}
def add(d,k,v,t): d[k]=d.get(k,0)+(v==t)
for p1,p2,r1,r2,eps,o,o2 in out:
    u1,v1,u2,v2=p1[0],p1[1],p2[0],p2[1]; X=o[1][0]; R=o[2]
    P=[]
    for (u,v,rr) in ((u1,v1,r1),(u2,v2,r2)):
        k=v+rr; c=u*u+v*v-rr*rr
        P.append(dict(
          A=(1/(2*k), -2*u/(2*k), c/(2*k)),
          B=(0.5/k, -u/k, 0.5*c/k),
          C=(1/(2*k), -u/k, c/(2*k)),
          D=(1/(2*v+2*rr), -2*u/(2*v+2*rr), (u*u+v*v-rr*rr)/(2*v+2*rr)),
          E=(1/(2*k), -2*u/(2*k), (u*u+(v*v-rr*rr))/(2*k)),
          F=(1/(2*k), -2*u/(2*k), (u*u+(v-rr)*(v+rr))/(2*k)),
          G=(1/(2*k), -u/k, (u*u+v*v-rr*rr)/(2*k)),
        ))
    for key in P[0]:
        a1,b1,c1=P[0][key]; a2,b2,c2=P[1][key]
        for xv,x in (('1',-(c1-c2)/(b1-b2)),('2',(c2-c1)/(b1-b2)),('3',-(c2-c1)/(b2-b1))):
            add(cx,key+xv,x,X)
        x=X
        for i,(a,b,c) in enumerate((P[0][key],P[1][key])):
            add(cr,key+'h'+str(i),(a*x+b)*x+c,R)
            add(cr,key+'s'+str(i),a*x*x+b*x+c,R)
            add(cr,key+'t'+str(i),a*(x*x)+b*x+c,R)
            add(cr,key+'u'+str(i),c+b*x+a*x*x,R)
print(cx);print({k:v for k,v in cr.items() if v>60})
