import pickle, math, sys
sys.path.insert(0,'/work/main/reference_data/esys/findings/fillin')
from oracle import fillinwp2
cases=pickle.load(open('c1.pkl','rb'))
c={'xm':0,'ym':0,'xym':0,'ym_Dneg_vs_base':0}
for p1,p2,r1,r2,o in cases:
    a=fillinwp2(p1,p2,[0,0,0],[-1,0,0],r1,r2)           # above, D-
    b=fillinwp2([-p1[0],p1[1],0],[-p2[0],p2[1],0],[0,0,0],[1,0,0],r1,r2)  # x-mirrored, D+
    d=fillinwp2([p1[0],-p1[1],0],[p2[0],-p2[1],0],[0,0,0],[1,0,0],r1,r2)  # y-mirrored, D+
    e=fillinwp2([-p1[0],-p1[1],0],[-p2[0],-p2[1],0],[0,0,0],[1,0,0],r1,r2) # xy
    c['xm']+= a[2]==b[2] and a[1][0]==-b[1][0]
    c['ym']+= d[2]==o[2] and d[1][0]==o[1][0]
    c['xym']+= e[2]==a[2] and e[1][0]==-a[1][0]
    f=fillinwp2([-p1[0],p1[1],0],[-p2[0],p2[1],0],[0,0,0],[-1,0,0],r1,r2)  # x-mirror, D-
    c['ym_Dneg_vs_base']+= f[2]==o[2] and f[1][0]==-o[1][0]
print(c)
