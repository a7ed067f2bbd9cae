import pickle, math
from fractions import Fraction as F
L=pickle.load(open('cdu0.pkl','rb'))
nx=math.nextafter
cnt={}
for p1,p2,r1,r2,o in L:
    u=p1[0]; v1,v2=p1[1],p2[1]; R=o[2]; X=o[1][0]
    # s such that u - s == X ; find all s candidates near u-X
    s0=u-X
    ss=[]
    s=s0
    for _ in range(6): s=nx(s,0)
    for _ in range(12):
        if u-s==X: ss.append(s)
        s=nx(s,math.inf)
    W={}
    k1=v1+r1;k2=v2+r2;n1=u*u+v1*v1;n2=u*u+v2*v2
    for i,(v,rr,k,nn) in enumerate(((v1,r1,k1,n1),(v2,r2,k2,n2))):
        W['a%d'%i]=(R+rr)**2-(R-v)**2
        W['b%d'%i]=(R+rr)*(R+rr)-(R-v)*(R-v)
        W['c%d'%i]=2*R*k-(v*v-rr*rr)
        W['d%d'%i]=2*R*k-v*v+rr*rr
        W['e%d'%i]=u*u-(nn-rr*rr-2*k*R)
        W['f%d'%i]=u*u-((nn-rr*rr)-2*k*R)
        W['g%d'%i]=u*u-(nn-2*v*R-(R+rr)**2+R*R)
        W['h%d'%i]=(R+rr)**2-(v-R)**2
        W['i%d'%i]=(R+rr-(v-R))*(R+rr+(v-R))
        W['j%d'%i]=(2*R+rr-v)*(rr+v)
        W['k%d'%i]=u*u-(u*u+(v-R)**2-(R+rr)**2)
    for k,w in W.items():
        cnt[k]=cnt.get(k,0)+(w>=0 and math.sqrt(w) in ss)
print(cnt)
