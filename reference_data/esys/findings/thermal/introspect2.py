# Constructor signatures and defaults (boost overload errors), without MPI: /usr/bin/python3 introspect2.py
from esys.lsm import *
from esys.lsm.util import *
def tryit(s):
    try:
        r = eval(s)
        print("OK  ", s, "->", r)
        return r
    except Exception as e:
        print("ERR ", s, "->", type(e).__name__, str(e).replace("\n", " | "))
for cls in ["RotThermalSphere", "RotSphereVi", "RotThermalElasticPrms", "RotThermalFrictionPrms", "RotThermalBondPrms"]:
    tryit(cls + "(1,2,3,4,5,6,7,8,9,10,11,12,13,14,15,16,17)")
    tryit(cls + "()")
p = tryit("RotThermalSphere(id=3, posn=Vec3(1,2,3), radius=0.5, mass=2.0)")
for g in [m for m in dir(p) if m.startswith('get')]:
    tryit("p.%s()" % g)
for s in ["setCp", "setTemperature", "setEquilibRadius", "setEquilibTemperature", "setExpansionCoeff0", "setExpansionCoeff1", "setExpansionCoeff2"]:
    tryit("p.%s(1.25)" % s)
for g in ["getCp", "getTemperature", "getEquilibRadius", "getEquilibTemperature", "getExpansionCoeff0", "getExpansionCoeff1", "getExpansionCoeff2", "getRad", "getMass"]:
    tryit("p.%s()" % g)
q = tryit("RotSphereVi(id=3, posn=Vec3(1,2,3), radius=0.5, mass=2.0)")
for g in [m for m in dir(q) if m.startswith('get')]:
    tryit("q.%s()" % g)
tryit("q.setAngularVelocityT(Vec3(1,2,3))")
tryit("q.getAngularVelocityT()")
tryit("q.getAngularVelocity()")
tryit("RotThermalElasticPrms(name='a', normalK=1.0, diffusivity=2.0)")
tryit("RotThermalElasticPrms('a', 1.0, 2.0)")
tryit("RotThermalFrictionPrms('a', 1.0, 0.3, 0.4, 2.0, 3.0)")
tryit("RotThermalFrictionPrms(name='a', normalK=1.0, dynamicMu=0.3, staticMu=0.4, shearK=2.0, diffusivity=3.0)")
for cls in ["RotThermalElasticPrms", "RotThermalFrictionPrms", "RotThermalBondPrms"]:
    print(cls, eval(cls).__init__.__doc__ is not None)
# print the boost signature via wrong type
tryit("RotThermalElasticPrms('a','b','c')")
tryit("RotThermalFrictionPrms('a','b','c','d','e','f')")
tryit("RotThermalBondPrms('a')")
tryit("RotThermalSphere('a')")
tryit("RotSphereVi('a')")
tryit("RotSphere('a')")
for name in dir():
    pass
import esys.lsm as L
print([n for n in dir(L) if 'herm' in n or 'Vi' in n])
print(RotThermalSphere.__mro__, RotSphereVi.__mro__)
