from common import *
def desc(p): return (type(p).__name__, p.getId(), str(p.getPos()), p.getRad(), p.getTag(), p.getMass())
for n in ['ParticleCollection','Grain','GrainCollection']:
    C = globals()[n]
    print("=====", n, "MRO", [b.__name__ for b in C.__mro__])
    T(n+".__doc__")
    for m in sorted(C.__dict__):
        if not m.startswith('__') or m in ('__init__','__iter__','__len__'):
            d = getattr(C, m).__doc__
            print("   %s doc: %r" % (m, d))
pc = T("ParticleCollection()")
T("len(pc)"); T("pc.getNumParticles()"); T("list(pc)")
T("pc.createParticle()")
p = T("pc.createParticle(SimpleSphere(Vec3(1,2,3), 0.5, 7, 3))")
print("returned:", desc(p) if p is not None else None)
p2 = T("pc.createParticle(SimpleSphere(Vec3(-1,0,0), 0.25, 2, 1))")
T("len(pc)"); T("pc.getNumParticles()")
it = T("iter(pc)")
print("iter:", [desc(x) for x in pc])
T("str(pc.getParticleBBox())")
X("pc.translate(Vec3(1,1,1))")
print("after translate:", [desc(x) for x in pc], str(pc.getParticleBBox()))
X("p.setRad(9.0)")
print("after p.setRad(9) on returned object:", [desc(x) for x in pc])
X("list(pc)[0].setRad(0.6)")
print("after list(pc)[0].setRad(0.6):", [desc(x) for x in pc])
T("pc.rotate()")
X("pc.rotate(Vec3(0,0,3.141592653589793/2), Vec3(0,0,0))")
print("after rotate z 90deg about origin:", [desc(x) for x in pc])
T("str(ParticleCollection().getParticleBBox())")
T("pc.createParticle(1)")
import pickle
T("len(pickle.loads(pickle.dumps(pc)))")
T("pc.__getstate__()")
