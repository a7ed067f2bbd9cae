# trees over the leaves n3, -n1, -r3^2, +r1^2 for the p3 row's constant (odd-radius-3 cases)
import pickle, math, sys
sys.path.insert(0,'../fillin2')
from trees import trees, evalall, show
from uinf import S, run
TR=trees(range(4)); names=['n3','-n1','-r3r3','r1r1']
cnt=[0]*len(TR)
for P,rs,o in S[2]:
    (x1,y1),(x2,y2),(x3,y3)=P; r1,r2,r3=rs
    n=[x*x+y*y for x,y in P]; e0=0.5*(n[1]-n[0])
    V=evalall(range(4),[n[2],-n[0],-(r3*r3),r1*r1])
    for i,v in enumerate(V): cnt[i]+=run(P,rs,e0,0.5*v)==(o[2],tuple(o[1][:2]))
for i in sorted(range(len(TR)),key=lambda i:-cnt[i])[:6]: print(cnt[i],show(TR[i],names))
