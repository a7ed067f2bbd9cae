"""Y-line fingerprint: root values from different forms, and the row at them"""
import math
from yc import ycand
u1,v1,r1,u2,v2,r2 = 2.25,1.828125,1.546875,-1.3125,2.140625,0.921875
al=0.890625
P1=(v1,u1); P2=(v2,u2)
for disc in (1,2):
    c=ycand(P1,P2,r1,r2,1.0,disc=disc); I=c[2]
    qa,qb,qc=I['qa'],I['qb'],I['qc']; s=math.sqrt(I['d'])
    xm=(-qb-s)/(2*qa); xp=(-qb+s)/(2*qa)
    fs={'xm':xm,'xp':xp,'vm':qc/(qa*xp),'wm':2*qc/(-qb+s),'sm':-qb/qa-xp}
    print('disc',disc,'qa',qa,'qb',qb,'qc',qc,'Y0',I['Y0'],'Y1',I['Y1'])
    for k,v in fs.items():
        print('  ',k,(v-al)*2**52,' row*2^52', (I['Y0']+I['Y1']*v)*2**52)
