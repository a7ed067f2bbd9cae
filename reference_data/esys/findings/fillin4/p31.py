import sys, random, math
sys.path.insert(0,'/work/main/reference_data/esys/findings/fillin')
from oracle import fillinwp2
random.seed(7)
g=2.0**-8; n=0; cnt={}
def add(k,v): cnt[k]=cnt.get(k,0)+bool(v)
for _ in range(3000):
    u=random.randint(-200,200)*g
    p1=[u, random.randint(30,200)*g,0.0]; p2=[u, random.randint(30,200)*g,0.0]
    r1=random.randint(5,100)*g; r2=random.randint(5,100)*g
    if r1>=p1[1] or r2>=p2[1]: continue
    if abs(p1[1]-p2[1])<r1+r2: continue
    o=fillinwp2(p1,p2,[0.0,0.0,0.0],[1.0,0.0,0.0],r1,r2)
    if not o[0]: continue
    n+=1
    v1,v2=p1[1],p2[1]; k1=v1+r1;k2=v2+r2; kk=k2-k1
    n1=u*u+v1*v1; n2=u*u+v2*v2
    R=o[2]; X=o[1][0]
    add('smallx',X<u)
    add('kkpos',kk>0)
    add('r_h',R==((n2-r2*r2)-(n1-r1*r1))/(2*kk))
    e0=0.5*((n2-(r2*r2-r1*r1))-n1)
    add('r_e0',R==e0/(v2-v1-(r1-r2)))
    add('r_e0b',R==e0/kk)
    add('r_v',R==((v2*v2-r2*r2)-(v1*v1-r1*r1))/(2*kk))
    for i,(v,rr) in enumerate(((v1,r1),(v2,r2))):
        add('x_m%d'%i, X==u-math.sqrt((R+rr)**2-(R-v)**2))
        add('x_m2%d'%i, X==u-math.sqrt((R+rr)*(R+rr)-(R-v)*(R-v)))
        add('x_m3%d'%i, X==u-math.sqrt(2*R*(v+rr)-(v*v-rr*rr)))
    if n>=200: break
print(n,cnt)
