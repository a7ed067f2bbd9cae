import sys; sys.path.insert(0,'../fillin')
from oracle import fillinwp2
from cand import wp2
u1,v1,r1,u2,v2,r2 = 2.25,1.828125,1.546875,-1.3125,2.140625,0.921875
cases=[]
for s in (1,-1):
  cases.append(([s*u1,v1],[s*u2,v2],[1,0]))
  cases.append(([v1,s*u1],[v2,s*u2],[0,1]))
for p1,p2,D in cases:
  o=fillinwp2(p1+[0],p2+[0],[0,0,0],D+[0],r1,r2)
  print('LIB', o[1][:2], (o[2]-0.890625)*2**46)
  for param in (0,1):
    for q in (1,2):
      for rf in (0,1):
        c=wp2(p1,p2,[0,0],D,r1,r2,param,q,rf)
        if c: print('  ',param,q,rf,c[0],(c[1]-0.890625)*2**46, 'MATCH' if (c[0][0],c[0][1],c[1])==(o[1][0],o[1][1],o[2]) else '')
