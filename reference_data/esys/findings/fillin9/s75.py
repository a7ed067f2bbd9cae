"""generic-double probes on axis lines (packer-like: Q a box corner, D = +-e_x / +-e_y, discs near the wall): final9 vs library"""
import sys, random, collections
sys.path.insert(0,'../fillin')
from oracle import fillinwp2
from final9 import fillinwp2d as wp
random.seed(75)
st=collections.Counter()
corners=[(0.0,0.0),(10.0,20.0),(-1.5,2.0),(0.1,-0.3)]
for it in range(1500):
    Q=random.choice(corners)
    ax=random.randint(0,1); sg=random.choice((1.0,-1.0))
    D=[0.0,0.0]; D[ax]=sg
    r1=random.uniform(0.2,1.0); r2=random.uniform(0.2,1.0)
    side=random.choice((1,-1))
    def pt(r):
        t=random.uniform(0,3); s=side*random.uniform(0.0,2.5)
        p=[0.0,0.0]; p[ax]=Q[ax]+t; p[1-ax]=Q[1-ax]+s; return p
    p1=pt(r1); p2=pt(r2)
    ol=fillinwp2(p1+[0.0],p2+[0.0],[Q[0],Q[1],0.0],D+[0.0],r1,r2)
    m=wp(p1,p2,list(Q),D,r1,r2)
    k='generic axis '
    st[k+'n']+=1; st[k+'decision']+=(m is not None)==ol[0]
    if ol[0]:
        st[k+'fits']+=1; st[k+'r bit']+= m is not None and m[1]==ol[2]
        st[k+'all bit']+= m is not None and m[1]==ol[2] and m[0][0]==ol[1][0] and m[0][1]==ol[1][1]
        if m is not None:
            st[k+'|dr|<1e-12']+= abs(m[1]-ol[2])<1e-12
print(dict(st))
