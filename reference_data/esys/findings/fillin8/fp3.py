import sys; sys.path.insert(0,'../fillin')
from oracle import fillinwp2
from cand2 import wp2o
u1,v1,r1,u2,v2,r2 = 2.25,1.828125,1.546875,-1.3125,2.140625,0.921875
for s in (1,-1):
  for p1,p2,D in (([s*u1,v1],[s*u2,v2],[1.0,0.0]), ([v1,s*u1],[v2,s*u2],[0.0,1.0])):
    o=fillinwp2(p1+[0],p2+[0],[0,0,0],D+[0],r1,r2)
    print('LIB', o[1][:2], (o[2]-0.890625)*2**46)
    for c in (1.0,-1.0):
      for q in (1,2):
        cc=wp2o(p1,p2,[0.0,0.0],D,r1,r2,c,param=0,qdisc=q)
        print('  ',c,q,cc[0],(cc[1]-0.890625)*2**46, 'MATCH' if (cc[0][0],cc[0][1],cc[1])==(o[1][0],o[1][1],o[2]) else '')
