import sys, random, pickle
sys.path.insert(0,'/work/main/reference_data/esys/findings/fillin')
from oracle import fillinwp2
random.seed(4)
g=2.0**-6; res=[]
for _ in range(600):
    M=[random.randint(-40,40)*g, random.randint(20,60)*g]
    r=random.randint(4,20)*g
    ps=[];rs=[]
    for i in range(2):
        s=random.randint(2,6); ri=5*s*g-r
        if ri<=0: break
        sx=random.choice((-1,1)); dx,dy=random.choice(((3,4),(4,3),(-3,4),(-4,3),(3,-4),(4,-3),(5,0),(0,5),(0,-5)))
        ps.append([M[0]+sx*dx*s*g, M[1]+dy*s*g, 0.0]); rs.append(ri)
    if len(ps)<2: continue
    if ps[0][1]-rs[0]<M[1]-r or ps[1][1]-rs[1]<M[1]-r: continue
    # shift so line y=0
    sh=M[1]-r
    p1=[ps[0][0],ps[0][1]-sh,0.0]; p2=[ps[1][0],ps[1][1]-sh,0.0]
    o=fillinwp2(p1,p2,[0.0,0.0,0.0],[1.0,0.0,0.0],rs[0],rs[1])
    res.append((p1,p2,rs[0],rs[1],(M[0],r),o))
pickle.dump(res,open('cp.pkl','wb'))
ok=[x for x in res if x[5][0]]
ex=[x for x in ok if x[5][2]==x[4][1] and x[5][1][0]==x[4][0]]
print(len(res),len(ok),len(ex))
bad=sorted(ok,key=lambda x:-abs(x[5][2]-x[4][1]))
for p1,p2,r1,r2,(X,R),o in bad[:12]:
    print(p1[:2],p2[:2],r1,r2,X,R,'err r %.2e x %.2e'%(o[2]-R,o[1][0]-X), 'kk',(p2[1]+r2)-(p1[1]+r1))
