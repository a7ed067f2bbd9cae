from common import *
import sys
S = lambda x,i,r=1.0: SimpleSphere(Vec3(x,0,0),r,i)
which = sys.argv[1]
cls = ConnectionFinder if sys.argv[2]=='CF' else DistConnections
if which == 'ssc':
    ssc = SimpleSphereCollection(); ssc.create(S(0,0)); ssc.create(S(2,1))
    c = cls(0.0,0,ssc)
elif which == 'gen':
    c = cls(0.0,0,(S(2*i,i) for i in range(3)))
elif which == 'gen2':
    g = (S(2*i,i) for i in range(3))
    c = cls(0.0,0,g); print("remaining in gen:", len(list(g)))
elif which == 'tuple':
    c = cls(0.0,0,tuple(S(2*i,i) for i in range(3)))
print(which, cls.__name__, "n=", c.getNumParticles(), [(x.getId1(), x.getId2(), x.getTag()) for x in c]); sys.stdout.flush()
