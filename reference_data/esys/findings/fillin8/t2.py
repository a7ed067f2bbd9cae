"""Y line (D=e_y): param x. Which of q1/q2 fits; misses' ulp errors."""
import sys, random, collections, math, pickle; sys.path.insert(0,'../fillin')
from oracle import fillinwp2
from cand import wp2
random.seed(1)
def g(a,b): return round(random.uniform(a,b)*256)/256
cases=[]
for it in range(400):
    u1,u2 = g(-2,2), g(-2,2); r1,r2 = g(0.3,1.5), g(0.3,1.5); v1 = g(0.1,2.5); v2 = g(0.1,2.5)
    p1,p2,D = [v1,u1],[v2,u2],[0.0,1.0]
    o = fillinwp2(p1+[0.0], p2+[0.0], [0.0,0.0,0.0], D+[0.0], r1, r2)
    if o[0]: cases.append((p1,p2,r1,r2,o))
pickle.dump(cases, open('/tmp/f8/ycases.pkl','wb'))
st=collections.Counter()
for p1,p2,r1,r2,o in cases:
    c1 = wp2(p1,p2,[0.0,0.0],[0.0,1.0],r1,r2,0,1); c2 = wp2(p1,p2,[0.0,0.0],[0.0,1.0],r1,r2,0,2)
    k=(c1[1]==o[2], c2[1]==o[2]); st[k]+=1
    if k==(False,False) and st[k]<15:
        print('%+.1f %+.1f ulp  kk=%.3f du=%.3f r=%.3f x=%.3f y=%.3f' % ((c1[1]-o[2])/math.ulp(o[2]), (c2[1]-o[2])/math.ulp(o[2]), (p2[0]+r2)-(p1[0]+r1), p2[1]-p1[1], o[2], o[1][0], o[1][1]))
print(st)
