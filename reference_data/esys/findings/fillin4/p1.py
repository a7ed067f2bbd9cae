import sys, random, math
sys.path.insert(0,'/work/main/reference_data/esys/findings/fillin')
from oracle import fillinwp2
from fractions import Fraction as F
random.seed(1)
g=2.0**-8
cases=[]
while len(cases)<200:
    p1=[random.randint(-200,200)*g, random.randint(30,200)*g,0.0]
    p2=[random.randint(-200,200)*g, random.randint(30,200)*g,0.0]
    r1=random.randint(5,100)*g; r2=random.randint(5,100)*g
    if r1>=p1[1] or r2>=p2[1]: continue
    o=fillinwp2(p1,p2,[0.0,0.0,0.0],[1.0,0.0,0.0],r1,r2)
    if o[0]: cases.append((p1,p2,r1,r2,o))
import pickle; pickle.dump(cases,open('c1.pkl','wb'))
# error analysis vs exact with high precision
import decimal
decimal.getcontext().prec=60
Dm=decimal.Decimal
def exact(p1,p2,r1,r2):
    u1,v1,u2,v2=map(Dm,(p1[0],p1[1],p2[0],p2[1])); r1=Dm(r1); r2=Dm(r2)
    k1=v1+r1;k2=v2+r2;c1=u1*u1+v1*v1-r1*r1;c2=u2*u2+v2*v2-r2*r2
    A=k2-k1;B=-2*(k2*u1-k1*u2);C=k2*c1-k1*c2
    sols=[]
    if A==0: xs=[-C/B]
    else:
        d=(B*B-4*A*C).sqrt(); xs=[(-B-d)/(2*A),(-B+d)/(2*A)]
    for x in xs:
        r=(x*x-2*u1*x+c1)/(2*k1)
        if r>0: sols.append((r,x))
    return min(sols)
def ulp(x): return math.ulp(x)
for p1,p2,r1,r2,o in cases[:30]:
    r,x=exact(p1,p2,r1,r2)
    print('%8.3f %8.3f   dr=%6.2f ulp dx=%6.2f ulp dy-r %s'%(float(r),float(x),float((Dm(o[2])-r)/Dm(ulp(o[2]))),float((Dm(o[1][0])-x)/Dm(ulp(o[1][0]))), o[1][1]==o[2]))
