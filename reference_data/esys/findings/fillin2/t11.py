import sys, random, math
sys.path.insert(0,'/work/main/reference_data/esys/findings/fillin')
from oracle import fillin3
random.seed(4)
def unit(v):
    n=math.sqrt(sum(x*x for x in v)); return [x/n for x in v]
res={}
for trial in range(6):
  C=[random.uniform(0.2,0.5) for _ in range(3)]; R=0.3; rr=0.2
  for j in (1,2,3):
    for k in range(3):
        # p1 = 0 at distance R+rr from C: choose C so |C|=R+rr
        Cn=unit(C); Cc=[x*(R+rr) for x in Cn]
        pts=[[0.0,0.0,0.0]]
        for i in (1,2,3):
            while True:
                u=unit([random.gauss(0,1) for _ in range(3)])
                if i==j:
                    # need Cc[k]+(R+rr)u[k]=0
                    t=-Cc[k]/(R+rr)
                    if abs(t)>=1: continue
                    o=[u[q] for q in range(3) if q!=k]; s=math.sqrt(1-t*t)/math.sqrt(o[0]**2+o[1]**2)
                    u2=[0,0,0]; u2[k]=t; qq=[q for q in range(3) if q!=k]; u2[qq[0]]=o[0]*s; u2[qq[1]]=o[1]*s; u=u2
                break
            pts.append([Cc[q]+(R+rr)*u[q] for q in range(3)])
        outs=[set() for _ in range(4)]; oks=0
        for m in (1.0,1.25,1.5,1.75,1.125,1.375,1.625,1.875,1.0625,1.3125):
            q=[list(p) for p in pts]; q[j][k]=m*2.0**-200
            o=fillin3(*q,rr,rr,rr,rr)
            if o[0]:
                oks+=1
                for i in range(3): outs[i].add(o[1][i])
                outs[3].add(o[2])
        res.setdefault((j,k),[]).append((oks,[len(s) for s in outs]))
for k,v in sorted(res.items()): print(k,v)
