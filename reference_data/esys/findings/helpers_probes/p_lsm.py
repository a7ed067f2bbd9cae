from esys.lsm import *
names = [x for x in dir(LsmMpi) if not x.startswith('__')]
print(len(names))
for k in ['Trigger','Saver','Interaction','Connection','Buoyancy','visit','Scalar','Field','Group','Bond']:
    print(k, [n for n in names if k.lower() in n.lower()])
for m in ['createConnections','createBuoyancy','addScalarTriangleSaveField','visitNodeRefs2d','visitRefStressPairs2d','createFieldSaver','createInteractionGroup','getNumInteractions','createInteractionGroupTagged','visitNodeRefs','visitRefStressPairs']:
    f = getattr(LsmMpi, m, None)
    print("=====", m, "present" if f else "MISSING")
    if f: print(f.__doc__)
