exec(open('t11.py').read().split('res={}')[0])
import math
random.seed(4)
C=[random.uniform(0.2,0.5) for _ in range(3)]; R=0.3; rr=0.2
def build(j,k):
    Cn=unit(C); Cc=[x*(R+rr) for x in Cn]
    pts=[[0.0,0.0,0.0]]
    for i in (1,2,3):
        while True:
            u=unit([random.gauss(0,1) for _ in range(3)])
            if i==j:
                t=-Cc[k]/(R+rr)
                o=[u[q] for q in range(3) if q!=k]; s=math.sqrt(1-t*t)/math.sqrt(o[0]**2+o[1]**2)
                u2=[0,0,0]; u2[k]=t; qq=[q for q in range(3) if q!=k]; u2[qq[0]]=o[0]*s; u2[qq[1]]=o[1]*s; u=u2
            break
        pts.append([Cc[q]+(R+rr)*u[q] for q in range(3)])
    return pts
pts=build(2,0)
print(pts)
for e in list(range(990,1075,4))+[1073,1074]:
    q=[list(p) for p in pts]; q[2][0]=2.0**-e
    o=fillin3(*q,rr,rr,rr,rr)
    print(e,o[0],o[1],o[2])
