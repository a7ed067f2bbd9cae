from base import *
for rr in ([0.2]*4, rs0):
  for off in (0.0, 2.0**-20, 0.375):
    for (j,k) in ((2,0),(3,2)):
      outs=set()
      for m in (1.0,1.25,1.5,1.75,1.125,1.375,1.625,1.875):
        q=[list(p) for p in ps]
        for p in q: p[k]+=off   # translate axis k (exact for off=2^-20? check)
        q[j][k]=off+m*2.0**-50
        assert q[j][k]-off==m*2.0**-50
        o=fillin3(*q,*rr)
        outs.add((o[1],o[2]))
      print(rr[1]==0.2, off, j,k, len(outs))
