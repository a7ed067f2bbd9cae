# Introspection of thermal classes without MPI: /usr/bin/python3 introspect.py
from esys.lsm import *
from esys.lsm.util import *
for cls in [RotThermalSphere, RotSphereVi, RotSphere, RotThermalElasticPrms, RotThermalFrictionPrms, RotThermalBondPrms]:
    print("=====", cls.__name__)
    print("doc init:", cls.__init__.__doc__)
    print("methods:", [m for m in dir(cls) if not m.startswith('__')])
