import pickle, math, sys, decimal
sys.path.insert(0,'/work/main/reference_data/esys/findings/fillin')
from oracle import fillinwp2
s1=open('p1.py').read(); exec(s1[s1.index('import decimal'):s1.index('def ulp')])
cases=pickle.load(open('c1.pkl','rb'))
T=256.0; rows=[]
for p1,p2,r1,r2,o in cases:
    r,x=exact(p1,p2,r1,r2)
    k1=p1[1]+r1;k2=p2[1]+r2; du=p2[0]-p1[0]; kk=k2-k1
    o2=fillinwp2(p1,p2,[-T,0,0],[1,0,0],r1,r2)
    e=float(Dm(o2[2])-r)
    rows.append((abs(e)/(T*T*1.1e-16),du,kk,k1,k2,float(x)-p1[0],float(x)-p2[0],float(r),-du/kk if kk else 0))
rows.sort()
fmt=lambda R:' '.join('%8.3f'%z for z in R)
for R in rows[-15:]: print(fmt(R))
print()
for R in rows[:15]: print(fmt(R))
