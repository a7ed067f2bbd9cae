# Does setTemperature set the equilibrium temperature? (no MPI): /usr/bin/python3 inherit.py
from esys.lsm import *
from esys.lsm.util import *
p = RotThermalSphere(id=0, posn=Vec3(0, 0, 0), radius=1.0, mass=1.0)
print("fresh", p.getTemperature(), p.getEquilibTemperature(), p.getCp(), p.getEquilibRadius())
p.setTemperature(5.0)
print("after setTemperature(5)", p.getTemperature(), p.getEquilibTemperature())
p.setEquilibTemperature(7.0)
print("after setEquilibTemperature(7)", p.getTemperature(), p.getEquilibTemperature())
q = RotThermalSphere(p)
print("copy", q.getTemperature(), q.getEquilibTemperature(), q.getId())
p.setEquilibRadius(3.0)
print("after setEquilibRadius(3)", p.getRad(), p.getEquilibRadius())
print(RotThermalSphere(id=0, posn=Vec3(0, 0, 0), radius=2.0, mass=1.0).getEquilibRadius())
