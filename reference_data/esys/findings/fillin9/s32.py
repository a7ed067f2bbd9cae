"""neighbourhood of the D- failure case 1"""
import sys; sys.path.insert(0,'../fillin')
from oracle import fillinwp2
u1,v1,u2,v2,r1,r2=(0.234375, 0.828125, 0.515625, 1.140625, 0.296875, 0.265625)
base=[u1,v1,u2,v2,r1,r2]; names=['u1','v1','u2','v2','r1','r2']
for i in range(6):
    for dlt in (2**-20,-2**-20,2**-8,-2**-8,1e-3,-1e-3):
        p=list(base); p[i]+=dlt
        a=fillinwp2([p[0],p[1],0],[p[2],p[3],0],[0,0,0],[1,0,0],p[4],p[5])
        b=fillinwp2([p[0],p[1],0],[p[2],p[3],0],[0,0,0],[-1,0,0],p[4],p[5])
        print(names[i],dlt,'D+',a[0],a[1][:2] if a[0] else '','D-',b[0],b[1][:2] if b[0] else '')
# translations along the line (discs and Q together)
for T in (0.25,1.0,-0.5,3.0):
    a=fillinwp2([u1+T,v1,0],[u2+T,v2,0],[T,0,0],[-1,0,0],r1,r2); print('T',T,'D-',a)
# Q moved alone along the line
for T in (0.25,-0.25,1.0):
    a=fillinwp2([u1,v1,0],[u2,v2,0],[T,0,0],[-1,0,0],r1,r2); print('Q alone',T,'D-',a)
