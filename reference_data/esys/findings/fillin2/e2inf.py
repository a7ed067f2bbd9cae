import sys, random, math, mpmath
sys.path.insert(0,'/work/main/reference_data/esys/findings/fillin')
from oracle import fillin2
from trees import trees, evalall, show
mpmath.mp.dps=60
random.seed(12)
T=256.0
cases=[]
while len(cases)<40:
    P=[[random.uniform(-1,1)+T,random.uniform(-1,1)+T] for _ in range(3)]
    r=random.uniform(0.05,0.3)
    o=fillin2(P[0]+[0.0],P[1]+[0.0],P[2]+[0.0],r,r,r)
    if o[0]: cases.append((P,r,o))
names=['A0^2','A1^2','-2xA0','-2yA1','x^2','y^2','-r^2']
TR=trees(range(7)); print(len(TR))
for ref in range(3):
    good=None
    for P,r,o in cases:
        A0,A1=o[1][0],o[1][1]; x,y=P[ref]
        R=mpmath.mpf(o[2])
        # r=(s-2r)/2 -> s = 2R+2r ; s^2 = 4r^2+4qc -> qc = (s^2-4r^2)/4
        s=2*R+2*mpmath.mpf(r); qc=(s*s-4*mpmath.mpf(r)**2)/4
        tol=8*math.ulp(float(qc))+ 4*float(s)*math.ulp(float(s))
        vals=[A0*A0,A1*A1,-2*(x*A0),-2*(y*A1),x*x,y*y,-(r*r)]
        V=evalall(range(7),vals)
        ok=set(i for i,v in enumerate(V) if abs(v-float(qc))<=tol)
        good=ok if good is None else good&ok
    print(ref,len(good),[show(TR[i],names) for i in list(good)[:5]])
print('diag')
for P,r,o in cases[:8]:
    A0,A1=o[1][0],o[1][1]
    R=mpmath.mpf(o[2]); s=2*R+2*mpmath.mpf(r); qc=(s*s-4*mpmath.mpf(r)**2)/4
    ex=[(mpmath.mpf(A0)-P[k][0])**2+(mpmath.mpf(A1)-P[k][1])**2-mpmath.mpf(r)**2 for k in range(3)]
    U=math.ulp(T*T)
    row=[]
    for ref in range(3):
        x,y=P[ref]
        vals=[A0*A0,A1*A1,-2*(x*A0),-2*(y*A1),x*x,y*y,-(r*r)]
        V=evalall(range(7),vals)
        row.append(min(abs(v-float(qc)) for v in V)/U)
    print(['%.3f'%float((qc-e)/U) for e in ex], ['%.3f'%x for x in row])
