from common import *
import math, random
from p_cf_thr import thresh, found
forms = {
 'd-(r1+r2)<=md': lambda d,r1,r2,md: d-(r1+r2) <= md,
 'd-r1-r2<=md': lambda d,r1,r2,md: d-r1-r2 <= md,
 '(d-r1)-r2<=md': lambda d,r1,r2,md: (d-r1)-r2 <= md,
 'd<=r1+r2+md': lambda d,r1,r2,md: d <= r1+r2+md,
 'd<=md+r1+r2': lambda d,r1,r2,md: d <= (md+r1)+r2,
 'd<=(r1+r2)+md': lambda d,r1,r2,md: d <= (r1+r2)+md,
 'd2<=(r1+r2+md)^2': lambda d,r1,r2,md: d*d <= (r1+r2+md)**2,
 'd2<=(md+r1+r2)^2': lambda d,r1,r2,md: d*d <= ((md+r1)+r2)**2,
 'd2<=(r1+r2+md)*(r1+r2+md)': lambda d,r1,r2,md: d*d <= (r1+r2+md)*(r1+r2+md),
 'd-(r1+r2)-md<=0': lambda d,r1,r2,md: d-(r1+r2)-md <= 0,
}
random.seed(2)
ok = {k:0 for k in forms}; N=0
cases=[(0.5,0.3,0.1),(0.7,0.9,0.05)]+[(random.uniform(0.1,1.5),random.uniform(0.1,1.5),random.choice([0,0.1,random.uniform(0,0.3)])) for _ in range(60)]
for r1,r2,md in cases:
    t = thresh(r1,r2,md)
    tn = math.nextafter(t, 10)
    N+=1
    for k,f in forms.items():
        if f(t,r1,r2,md) and not f(tn,r1,r2,md): ok[k]+=1
print(N, ok)
