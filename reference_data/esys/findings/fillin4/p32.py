import sys, random, math, pickle
sys.path.insert(0,'/work/main/reference_data/esys/findings/fillin')
from oracle import fillinwp2
random.seed(7)
g=2.0**-8; L=[]
while len(L)<200:
    u=random.randint(-200,200)*g
    p1=[u, random.randint(30,200)*g,0.0]; p2=[u, random.randint(30,200)*g,0.0]
    r1=random.randint(5,100)*g; r2=random.randint(5,100)*g
    if r1>=p1[1] or r2>=p2[1]: continue
    if abs(p1[1]-p2[1])<r1+r2: continue
    o=fillinwp2(p1,p2,[0.0,0.0,0.0],[1.0,0.0,0.0],r1,r2)
    if o[0]: L.append((p1,p2,r1,r2,o))
pickle.dump(L,open('cdu0.pkl','wb'))
cnt={}
def add(k,v): cnt[k]=cnt.get(k,0)+bool(v)
sq=math.sqrt
for p1,p2,r1,r2,o in L:
    u=p1[0]; v1,v2=p1[1],p2[1]; k1=v1+r1;k2=v2+r2; kk=k2-k1
    n1=u*u+v1*v1; n2=u*u+v2*v2; c1=n1-r1*r1; c2=n2-r2*r2
    X=o[1][0]; R=o[2]
    A=k2-k1; B=-2*(k2*u-k1*u); C=k2*c1-k1*c2
    add('q1',X==(-B-sq(B*B-4*A*C))/(2*A)); add('q2',X==(-B+sq(B*B-4*A*C))/(2*A))
    p=B/A;q=C/A
    add('n1',X==-p/2-sq(p*p/4-q)); add('n2',X==-0.5*p-sq(0.25*p*p-q)); add('n3',X==(-p-sq(p*p-4*q))/2)
    # parabola forms: r = a_i x^2 + b_i x + c_i with a_i=1/(2k_i)
    a1=1/(2*k1);b1=-2*u/(2*k1);cc1=c1/(2*k1); a2=1/(2*k2);b2=-2*u/(2*k2);cc2=c2/(2*k2)
    AA=a1-a2;BB=b1-b2;CC=cc1-cc2
    add('pa',X==(-BB-sq(BB*BB-4*AA*CC))/(2*AA)); add('pb',X==(-BB+sq(BB*BB-4*AA*CC))/(2*AA))
    # x from r: circle
    for i,(v,rr) in enumerate(((v1,r1),(v2,r2))):
        add('c%d'%i, X==u-sq((R+rr)**2-(R-v)**2))
    # FillIn-style r-substitution: x^2 -2ux + (c_i - 2 k_i r) = 0
    for i,(ci,ki) in enumerate(((c1,k1),(c2,k2))):
        cq=ci-2*ki*R; add('s%d'%i, X==(2*u-sq(4*u*u-4*cq))/2); add('t%d'%i, X==u-sq(u*u-cq))
        cq=(n1 if i==0 else n2)-2*(v1 if i==0 else v2)*R-(R+(r1 if i==0 else r2))**2+R*R
print(len(L),cnt)
