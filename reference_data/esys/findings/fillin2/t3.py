from base import *
import random
random.seed(5)
# translate geometry so p1 generic; then put absolute coordinate 0 at various positions by choosing translation
cnt={}
for trial in range(30):
    j=random.randint(0,3); k=random.randint(0,2)
    t=[random.uniform(-1,1) for _ in range(3)]
    t[k]=-ps[j][k]   # makes p_j.k absolute zero
    q=[[p[i]+t[i] for i in range(3)] for p in ps]
    ok,M,r=fillin3(*q,*rs0)
    cnt.setdefault((j,k),[]).append(ok)
print(cnt)
