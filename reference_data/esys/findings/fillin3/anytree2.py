import pickle, math, sys
sys.path.insert(0,'../fillin2')
from trees import trees, evalall, show
from eqq import pre, root
cp=pickle.load(open('cp.pkl','rb'))
TR=trees(range(7)); names=['A0^2','A1^2','-2xA0','-2yA1','x2','y2','-r2']
from collections import Counter
tc=Counter(); nany=0
for P,r,o in cp[256.0][:60]:
    q=pre(P,r); A0,A1=q['A0'],q['A1']; hits=set()
    for k in range(3):
        x,y=P[k]
        V=evalall(range(7),[A0*A0,A1*A1,-2.0*x*A0,-2.0*y*A1,x*x,y*y,-r*r])
        for i,v in enumerate(V):
            if root(-1.0,-2.0*r,v)==o[2]: hits.add((k,i))
    nany+=bool(hits)
    for h in hits: tc[h]+=1
print('cases with a hit for some k,tree:',nany)
for (k,i),c in tc.most_common(8): print(k,c,show(TR[i],names))
