from common import *
import sys
S = lambda x,i,r=1.0: SimpleSphere(Vec3(x,0,0),r,i)
ssc = SimpleSphereCollection(); ssc.create(S(0,0)); ssc.create(S(2,1))
print("ssc", len(ssc), [ (s.getId(), tuple(s.getPos())) for s in ssc]); sys.stdout.flush()
which = sys.argv[1]
if which == 'a':
    c = ConnectionFinder(0.0,0,ssc); print("made"); sys.stdout.flush()
    print([(x.getId1(), x.getId2(), x.getTag()) for x in c])
elif which == 'b':
    c = ConnectionFinder(0.0,0,list(ssc)); print("made"); sys.stdout.flush()
    print([(x.getId1(), x.getId2(), x.getTag()) for x in c])
elif which == 'c':
    c = ConnectionFinder(0.0,0,(S(2*i,i) for i in range(3))); print("made"); sys.stdout.flush()
    print([(x.getId1(), x.getId2(), x.getTag()) for x in c])
elif which == 'd':
    c = ConnectionFinder(0.0,0,iter([S(2*i,i) for i in range(3)])); print("made"); sys.stdout.flush()
    print([(x.getId1(), x.getId2(), x.getTag()) for x in c])
elif which == 'e':
    c = ConnectionFinder(0.0,0,HexagBlock([2,2,2],0.5)); print(len(c))
    c = ConnectionFinder(0.0,0,CubicBlock([2,2,2],0.5)); print(len(c))
