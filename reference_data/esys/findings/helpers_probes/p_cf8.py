from common import *
S = lambda x,i,r=1.0: SimpleSphere(Vec3(x,0,0),r,i)
for cls in (ConnectionFinder, DistConnections):
  A = [S(0,0), S(2,1)]; B = [S(4,2), S(6,3)]; C=[S(1,4)]
  c = cls(0.0, 1)
  c.addParticles(A, 7)
  c.addParticles(B)
  print(cls.__name__, "kept-alive batches A,B:", [(x.getId1(), x.getId2(), x.getTag()) for x in c], c.getNumParticles())
  c.addParticles(C, 9)
  print(cls.__name__, "+C (overlaps 0 and 1):", [(x.getId1(), x.getId2(), x.getTag()) for x in c], c.getNumParticles())
  c2 = cls(0.0, 1, A); c2.addParticles(A, 4)
  print(cls.__name__, "A re-added tag 4:", [(x.getId1(), x.getId2(), x.getTag()) for x in c2], c2.getNumParticles())
