from base import *
import sys
j,k=int(sys.argv[1]),int(sys.argv[2]); N=int(sys.argv[3])
T=2.0**-1074
for sgn in (1,-1):
  prev=None; jumps=[]
  for n in range(1,N):
    out=run(j,k,sgn*n*T)
    if out!=prev: jumps.append((n,out[0],out[2]))
    prev=out
  print(sgn,len(jumps)); print(jumps[:60])
