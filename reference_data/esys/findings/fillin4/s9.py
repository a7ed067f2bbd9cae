import pickle, sys, math, itertools
sys.path.insert(0,'/work/main/reference_data/esys/findings/fillin')
from oracle import fillinwp2
out=pickle.load(open('c0.pkl','rb'))
G=[]
for p1,p2,r1,r2,eps,o,o2 in out[:60]:
    for e in (5.1e-9,6e-9,2e-8,1e-7,1e-6):
        q=[p2[0],p2[1]+e,0]
        a=fillinwp2(p1,q,[0,0,0],[1,0,0],r1,r2)
        G.append((p1,q,r1,r2,a))
pickle.dump(G,open('cgar.pkl','wb'))
exec(open('s7.py').read().split('res=[]')[0].replace("cs=pickle.load(open('cbig.pkl','rb'))",""))
g1={}; exec(open('s1.py').read().split('res=[]')[0].split('def cand')[1].join(['def cand','']) if False else '',g1)
res=[]
for V in itertools.product(range(3),range(2),range(4),range(5),range(6),range(3)):
    m=0;f=0
    for p1,p2,r1,r2,a in G:
        try: c=cand(p1,p2,r1,r2,V)
        except (ZeroDivisionError,OverflowError): c=None
        if c is None: f+=(not a[0]); continue
        m+= a[0] and c[0]==a[2]
    res.append((m+f,m,f,V))
res.sort(reverse=True); print(len(G),sum(not a[0] for *_,a in G)); print(res[:8])
