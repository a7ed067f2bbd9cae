"""fingerprint on X and Y lines, both D signs and mirrors; errors in units of 2^-52"""
import sys; sys.path.insert(0,'../fillin')
from oracle import fillinwp2
u1,v1,r1,u2,v2,r2 = 2.25,1.828125,1.546875,-1.3125,2.140625,0.921875
for s in (1,-1):
  for D in ((1,0,0),(-1,0,0)):
    o=fillinwp2([s*u1,v1,0],[s*u2,v2,0],[0,0,0],list(D),r1,r2)
    print('X s',s,'D',D, 'x*2^52',o[1][0]*2**52,'y-a',(o[1][1]-0.890625)*2**52,'r-a',(o[2]-0.890625)*2**52)
  for D in ((0,1,0),(0,-1,0)):
    o=fillinwp2([v1,s*u1,0],[v2,s*u2,0],[0,0,0],list(D),r1,r2)
    print('Y s',s,'D',D, 'x-a',(o[1][0]-0.890625)*2**52,'y*2^52',o[1][1]*2**52,'r-a',(o[2]-0.890625)*2**52)
