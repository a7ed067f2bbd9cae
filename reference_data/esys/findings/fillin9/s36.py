"""failing case 5 (mirrored, D+): tiny perturbations"""
import sys, math; sys.path.insert(0,'../fillin')
from oracle import fillinwp2
u1,v1,u2,v2,r1,r2=(-0.234375, 0.828125, -0.515625, 1.140625, 0.296875, 0.265625)   # mirrored -> fails with D+
base=[u1,v1,u2,v2,r1,r2]; names=['u1','v1','u2','v2','r1','r2']
print(fillinwp2([u1,v1,0],[u2,v2,0],[0,0,0],[1,0,0],r1,r2))
for i in range(6):
    row=[]
    for e in (52,50,48,46,44,40,30):
        for sgn in (1,-1):
            p=list(base); p[i]=p[i]+sgn*math.ulp(p[i])*2**(52-e) if True else 0
            a=fillinwp2([p[0],p[1],0],[p[2],p[3],0],[0,0,0],[1,0,0],p[4],p[5])
            row.append('%s%d:%s'%('+' if sgn>0 else '-',e,'T' if a[0] else 'F'))
    print(names[i],' '.join(row))
