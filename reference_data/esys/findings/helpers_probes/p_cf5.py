from common import *
S = lambda x,i,r=1.0: SimpleSphere(Vec3(x,0,0),r,i)
for cls in (ConnectionFinder, DistConnections):
  c = cls(0.0, 5, [S(0,0), S(2,1)])
  c.addParticles([S(1,2)])
  print(cls.__name__, "cross-batch deep overlap:", [(x.getId1(), x.getId2(), x.getTag()) for x in c])
  c = cls(0.0, 5, [S(0,0), S(2,1)])
  c.addParticles([S(0,0), S(2,1)], 2)
  print(cls.__name__, "re-add tag2 after tag5:", [(x.getId1(), x.getId2(), x.getTag()) for x in c], len(c))
  c = cls(0.0, 5, [S(0,0), S(2,1), S(0, 3), S(2, 2)])
  c.addParticles([S(2,0), S(0,1)], 2)
  print(cls.__name__, "mixed:", [(x.getId1(), x.getId2(), x.getTag()) for x in c], len(c))
  # HexagBlock passed as pList, and ParticleCollection / SimpleSphereCollection
  ssc = SimpleSphereCollection(); ssc.create(S(0,0)); ssc.create(S(2,1))
  print(cls.__name__, "from SimpleSphereCollection:", [(x.getId1(), x.getId2(), x.getTag()) for x in cls(0.0,0,ssc)])
  # generator
  print(cls.__name__, "from generator:", [(x.getId1(), x.getId2(), x.getTag()) for x in cls(0.0,0,(S(2*i,i) for i in range(3)))])
