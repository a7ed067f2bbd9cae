import sys; sys.path.insert(0,'../fillin7'); sys.path.insert(0,'../fillin')
from oracle import fillinwp2
u1,v1,r1,u2,v2,r2 = 2.25,1.828125,1.546875,-1.3125,2.140625,0.921875
for s in (1,-1):
  for D in ((1,0,0),(-1,0,0),(2,0,0),(1e-3,0,0)):
    o=fillinwp2([s*u1,v1,0],[s*u2,v2,0],[0,0,0],list(D),r1,r2)
    print(s,D,o, (o[2]-0.890625)*2**46, [x.hex() for x in o[1]])
  o=fillinwp2([s*u1,-v1,0],[s*u2,-v2,0],[0,0,0],[1,0,0],r1,r2); print('below',o,(o[2]-0.890625)*2**46)
  o=fillinwp2([v1,s*u1,0],[v2,s*u2,0],[0,0,0],[0,1,0],r1,r2); print('yline',o,(o[2]-0.890625)*2**46)
  o=fillinwp2([s*u2,v2,0],[s*u1,v1,0],[0,0,0],[1,0,0],r2,r1); print('swap',o,(o[2]-0.890625)*2**46)
