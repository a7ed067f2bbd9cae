exec(open('e2inf.py').read().split("names=")[0])
names=['A0^2','A1^2','-2xA0','-2yA1','x^2','y^2']
TR=trees(range(6))
from collections import Counter
for ref in range(3):
    C=Counter(); C2=Counter()
    for P,r,o in cases:
        A0,A1=o[1][0],o[1][1]; x,y=P[ref]
        vals=[A0*A0,A1*A1,-2*(x*A0),-2*(y*A1),x*x,y*y]
        V=evalall(range(6),vals)
        for i,v in enumerate(V):
            if v>0 and math.sqrt(v)-r==o[2]: C[i]+=1
        R=mpmath.mpf(o[2]); S=(R+r)**2
        for i,v in enumerate(V):
            if abs(v-S)<1e-3*math.ulp(T*T): C2[i]+=1
    print(ref,len(cases),[(show(TR[i],names),c) for i,c in C.most_common(3)],[(show(TR[i],names),c) for i,c in C2.most_common(3)])
