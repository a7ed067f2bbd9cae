import pickle, math, sys, decimal, itertools
sys.path.insert(0,'/work/main/reference_data/esys/findings/fillin')
from oracle import fillinwp2
s1=open('p1.py').read(); exec(s1[s1.index('import decimal'):s1.index('def ulp')])
exec(open('p21.py').read().split('for qv,rv')[0].replace('cases=pickle','#'))
src=open('/work/main/reference_data/esys/findings/fillin3/wp2.py').read()
exec(src[src.index('def cand'):src.index('for nv,sv')].replace('def cand','def cwp'))
cases=pickle.load(open('c1.pkl','rb'))
T=64.0
L=[];E=[[] for _ in range(4)]
for p1,p2,r1,r2,o in cases[:100]:
    r,x=exact(p1,p2,r1,r2)
    o2=fillinwp2(p1,p2,[-T,0,0],[1,0,0],r1,r2)
    P1=(p1[0]+T,p1[1]);P2=(p2[0]+T,p2[1])
    try:
        cs=[cand(P1,P2,r1,r2,0,1),cand(P1,P2,r1,r2,1,0),cwp(P1,P2,(0.0,0.0),(1.0,0.0),r1,r2,0,1,1,0),cwp(P1,P2,(0.0,0.0),(1.0,0.0),r1,r2,0,1,0,0)]
    except Exception: continue
    L.append(abs(float(Dm(o2[2])-r)))
    for i,c in enumerate(cs): E[i].append(abs(float(Dm(c[0])-r)))
for e in [L]+E:
    e.sort(); n=len(e); print('%.2e %.2e %.2e'%(e[n//2],e[int(n*.9)],e[-1]))
