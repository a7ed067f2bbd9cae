from base import *
print(ps)
for j in (1,2,3):
  for k in range(3):
    # find failure threshold by bisection on exponent
    res=[]
    for e in range(1000,1076):
        ok,M,r=run(j,k,2.0**-e)
        if not ok: res.append(e); break
    print(j,k,res, run(j,k,1e-310)[2], run(j,k,1e-300)[2])
