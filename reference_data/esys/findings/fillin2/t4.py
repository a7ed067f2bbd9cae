from base import *
import sys
j,k=int(sys.argv[1]),int(sys.argv[2])
T=2.0**-1074
prev=None; jumps=[]
sgn = 1 if ps[j][k]>0 else -1
for n in range(1,3001):
    ok,M,r=run(j,k,sgn*n*T)
    out=(ok,M,r)
    if out!=prev: jumps.append(n)
    prev=out
print(len(jumps)); print(jumps[:200])
