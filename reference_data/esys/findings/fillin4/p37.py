import pickle, math
from fractions import Fraction as F
L=pickle.load(open('cdu0.pkl','rb'))
nx=math.nextafter
for p1,p2,r1,r2,o in L[:40]:
    u=p1[0]; v1,v2=p1[1],p2[1]; R=o[2]; X=o[1][0]
    s0=u-X; s=s0
    for _ in range(8): s=nx(s,0)
    ss=[]
    for _ in range(16):
        if u-s==X: ss.append(s)
        s=nx(s,math.inf)
    # W interval: any W with sqrt(W) in ss
    lo=F(ss[0])**2; hi=F(ss[-1])**2
    Wt=(F(R)+F(r1))**2-(F(R)-F(v1))**2     # W from returned R, exact
    # exact r
    k1=F(v1)+F(r1);k2=F(v2)+F(r2)
    re=((F(v2)**2-F(r2)**2)-(F(v1)**2-F(r1)**2))/(2*(k2-k1))
    We=(re+F(r1))**2-(re-F(v1))**2
    U=F(math.ulp(float(Wt)))
    print('W=%.4f  interval [%.2f, %.2f] ulp rel to W(R);  W(exact r) at %.2f ; ns=%d'%(float(Wt),float((lo-Wt)/U),float((hi-Wt)/U),float((We-Wt)/U),len(ss)))
