# fixed points, scan the (equal) radius: is qc_lib + r^2 independent of r?
import sys, random, math
sys.path.insert(0,'/work/main/reference_data/esys/findings/fillin')
from oracle import fillin2
from fractions import Fraction as F
from collections import Counter
random.seed(3)
U=math.ulp(65536.0)
for T in (256.0,0.0):
  for trial in range(3):
    P=[[random.uniform(-1,1)+T,random.uniform(-1,1)+T,0.0] for _ in range(3)]
    vals=Counter(); base=None
    for i in range(300):
        r=0.05+i*0.0007
        o=fillin2(*P,r,r,r)
        if not o[0]: continue
        R=F(o[2]); s=2*R+2*F(r); qinf=(s*s-4*F(r)**2)/4
        big=qinf+F(r)**2
        if base is None: base=big
        vals[round(float((big-base)/U*64))/64]+=1
    print(T, sorted(vals.items())[:12], len(vals))
