"""fillin7/8 fingerprint through final9 and the library (X and Y lines, both D signs, mirrored)"""
import sys; sys.path.insert(0,'../fillin')
from oracle import fillinwp2
from final9 import fillinwp2d as wp
u1,v1,r1,u2,v2,r2 = 2.25,1.828125,1.546875,-1.3125,2.140625,0.921875
for s in (1,-1):
    for lab,p1,p2,Ds in (('X',[s*u1,v1],[s*u2,v2],([1.0,0.0],[-1.0,0.0])),('Y',[v1,s*u1],[v2,s*u2],([0.0,1.0],[0.0,-1.0]))):
        for D in Ds:
            o=fillinwp2(p1+[0.0],p2+[0.0],[0,0,0],D+[0.0],r1,r2); m=wp(p1,p2,[0.0,0.0],D,r1,r2)
            print(lab,'mirror' if s<0 else 'orig  ',D,'lib',o[1][:2],o[2],' model',m[0],m[1],' equal',m[1]==o[2] and m[0][0]==o[1][0] and m[0][1]==o[1][1])
