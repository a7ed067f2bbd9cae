from base import *
import math
for (j,k) in ((2,0),(3,0),(3,2)):
    print(j,k,ps[j][k])
    for e in range(1040,1064):
        ok,M,r=run(j,k,2.0**-e)
        ok2,M2,r2=run(j,k,1.5*2.0**-e)
        print(e, ok, r, M, ok2, r2)
