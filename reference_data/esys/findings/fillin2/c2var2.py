import pickle, itertools
from c2var import cand
S=pickle.load(open('d2c.pkl','rb'))
def score(T,V):
    m=[0,0]
    for p1,p2,p3,rs,o in T:
        try: x=cand(p1,p2,p3,rs,V)
        except ZeroDivisionError: x=None
        if x is None: continue
        m[0]+=x[2]==o[2]; m[1]+=(x[0]==o[1][0] and x[1]==o[1][1] and x[2]==o[2])
    return m
res=[]
for V in itertools.product(range(9),range(7),range(4),range(1)):
    res.append(([score(S[k],V) for k in ('eq','r1','r2','r3')],V))
res.sort(key=lambda t:-sum(x[0] for x in t[0]))
for r in res[:10]: print(r)
