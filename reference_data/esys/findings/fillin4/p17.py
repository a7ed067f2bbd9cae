import pickle, math, sys, random
sys.path.insert(0,'/work/main/reference_data/esys/findings/fillin')
from oracle import fillinwp2
random.seed(5)
g=2.0**-8
out=[]
while len(out)<200:
    p1=[random.randint(-200,200)*g, random.randint(30,200)*g,0.0]
    r1=random.randint(5,100)*g
    k=p1[1]+r1
    r2=random.randint(5,100)*g
    y2=k-r2
    if y2<=r2: continue
    p2=[random.randint(-200,200)*g, y2, 0.0]
    if p2[0]==p1[0]: continue
    o=fillinwp2(p1,p2,[0,0,0],[1,0,0],r1,r2)
    eps=random.choice((2.0**-40,2.0**-35,-2.0**-40,3*2.0**-42))
    o2=fillinwp2(p1,p2,[0,0,0],[1,0,0],r1,r2+eps)
    out.append((p1,p2,r1,r2,eps,o,o2))
import pickle; pickle.dump(out,open('c0.pkl','wb'))
print(sum(o[0] for *_,o,o2 in out), sum(o2[0] for *_,o,o2 in out))
print(sum(o[0] and o2[0] and o[2]==o2[2] for *_,o,o2 in out))
