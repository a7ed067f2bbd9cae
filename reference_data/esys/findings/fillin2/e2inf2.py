exec(open('e2inf.py').read().split("names=")[0])
names=['A0^2','A1^2','-2xA0','-2yA1','x^2','y^2','-r^2']
TR=trees(range(7))
from collections import Counter
for ref in range(3):
    C=Counter()
    for P,r,o in cases:
        A0,A1=o[1][0],o[1][1]; x,y=P[ref]
        R=mpmath.mpf(o[2]); s=2*R+2*mpmath.mpf(r); qc=(s*s-4*mpmath.mpf(r)**2)/4
        tol=1e-3*math.ulp(T*T)
        vals=[A0*A0,A1*A1,-2*(x*A0),-2*(y*A1),x*x,y*y,-(r*r)]
        V=evalall(range(7),vals)
        for i,v in enumerate(V):
            if abs(v-float(qc))<=tol: C[i]+=1
    print(ref,[(show(TR[i],names),c) for i,c in C.most_common(4)])
