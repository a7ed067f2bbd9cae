from base import *
from fractions import Fraction as F
rr=[0.2]*4
for (j,k) in ((2,0),(3,0),(3,2)):
    for m in (1.0,1.25,1.7,1.1,1.3):
        o=run(j,k,m*2.0**-100,rs=rr)
        M=o[1]
        # r from M
        rs=[ math.sqrt(sum((M[i]-ps[q][i])**2 for i in range(3)))-0.2 for q in range(4)]
        print(j,k,m,[x.hex() for x in M], o[2].hex(), [x.hex() for x in rs])
