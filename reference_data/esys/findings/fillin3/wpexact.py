# Sphere2D::FillInWP on exactly representable solutions (centre, radius and discs on a grid, the
# line y = M.y - r along D = (1,0)): is the library exact, whatever Q.x is?
import sys, random
sys.path.insert(0,'/work/main/reference_data/esys/findings/fillin')
from oracle import fillinwp2
random.seed(4)
res={'exact':0,'n':0,'ok':0}; bad=[]
g=2.0**-6
for _ in range(300):
    M=[random.randint(-40,40)*g, random.randint(20,60)*g]
    r=random.randint(4,20)*g
    ps=[];rs=[]
    for i in range(2):
        s=random.randint(2,6); ri=5*s*g-r
        if ri<=0: break
        sx=random.choice((-1,1)); dx,dy=random.choice(((3,4),(4,3)))
        ps.append([M[0]+sx*dx*s*g, M[1]+dy*s*g, 0.0]); rs.append(ri)
    if len(ps)<2: continue
    qx=random.choice((random.randint(-64,64)*g, random.uniform(-1,1)))
    o=fillinwp2(ps[0],ps[1],[qx,M[1]-r,0.0],[1.0,0.0,0.0],rs[0],rs[1])
    res['n']+=1; res['ok']+=o[0]
    if o[0] and o[2]==r and o[1][0]==M[0] and o[1][1]==M[1]: res['exact']+=1
    elif o[0]: bad.append((o[2]-r, o[1][0]-M[0], o[1][1]-M[1], qx))
print(res); print(bad[:8])
