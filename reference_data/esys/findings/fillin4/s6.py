import pickle, math, sys, decimal
sys.path.insert(0,'/work/main/reference_data/esys/findings/fillin')
from oracle import fillinwp2
s1=open('p1.py').read(); exec(s1[s1.index('import decimal'):s1.index('def ulp')])
cs=pickle.load(open('cpk.pkl','rb'))
import statistics
for p1,p2,r1,r2,R,gx,T in cs[:40]:
    if T!=0.0: continue
    r,x=exact(p1,p2,r1,r2)
    line=[]
    for TT in (4.0,16.0,64.0,256.0,1024.0,4096.0):
        o=fillinwp2(p1,p2,[-TT,0,0],[1,0,0],r1,r2)
        line.append(abs(float(Dm(o[2])-r)))
    kk=(p2[1]+r2)-(p1[1]+r1); du=p2[0]-p1[0]
    print('%6.3f %6.3f '%(kk,du)+' '.join('%9.2e'%z for z in line))
