from common import *
import pickle
P = ParticleIdPair
p = T("P(5, 2)")
T("str(p)"); T("len(p)"); T("p[0]"); T("p[1]"); T("p[2]"); T("p[-1]"); T("p[-2]"); T("p[-3]"); T("p['a']"); T("p[0:1]")
T("list(p)"); T("tuple(p)")
T("p.first"); T("p.second")
T("P(5,2) == P(5,2)"); T("P(5,2) == P(2,5)"); T("P(5,2) != P(5,2)"); T("P(5,2) == (5,2)")
T("P(1,9) < P(2,0)"); T("P(1,9) < P(1,10)"); T("P(2,0) < P(1,9)"); T("P(1,2) < P(1,2)"); T("P(1,2) > P(0,2)"); T("P(1,2) <= P(1,2)")
T("hash(P(5,2)) == hash(P(5,2))"); T("hash(P(5,2))"); T("hash(P(2,5))"); T("hash(P(0,0))"); T("hash(P(1,0))"); T("hash(P(0,1))")
T("p.__getinitargs__()"); T("p.__reduce__()")
T("pickle.loads(pickle.dumps(p))[0]")
T("{P(1,2), P(1,2)}.__len__()")
T("P(-1, 3)[0]")
T("P(1.0, 2)")
T("P(id1=3, id2=4)[1]")
T("sorted([P(3,1),P(1,5),P(1,2),P(2,0)])")
print([tuple(x) for x in sorted([P(3,1),P(1,5),P(1,2),P(2,0)])])
p[0] if False else None
X("p[0] = 7")
