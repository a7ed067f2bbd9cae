import esys.lsm as L
from esys.lsm import *
print([x for x in dir(L) if 'rig' in x.lower()])
for m in ['createConnections','createBuoyancy','addScalarTriangleSaveField','addVectorTriangleSaveField','visitNodeRefs2d','visitRefStressPairs2d','createFieldSaver','createInteractionGroup','createInteractionGroupTagged','removeInteractionGroup']:
    try: getattr(LsmMpi, m)(1,2,3,4,5,6,7,8,9)
    except Exception as e: print("=====", m, type(e).__name__); print(str(e))
# who mentions MaxTriggerPrms in docstrings
import inspect
for n in dir(L):
    o = getattr(L, n)
    if inspect.isclass(o):
        for mn in dir(o):
            try: d = getattr(o, mn).__doc__ or ''
            except Exception: continue
            if 'Trigger' in d or 'trigger' in d: print("TRIGGER-doc in", n, mn)
