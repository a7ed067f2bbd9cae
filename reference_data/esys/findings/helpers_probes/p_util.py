from common import *
import inspect, esys.lsm.util as U, logging
for name in ['getLogger','seedDefaultRng']:
    f = getattr(U, name)
    print(name, type(f), getattr(f,'__module__',None))
    try: print("  sig:", inspect.signature(f))
    except Exception as e: print("  sig: n/a", e)
    print("  doc:", repr(f.__doc__))
lg = T("getLogger()"); T("lg.name"); T("lg.level"); T("lg.getEffectiveLevel()"); T("lg.handlers"); T("lg is logging.getLogger('esys')"); T("lg is logging.getLogger()")
T("getLogger('foo').name")
T("getLogger('esys.lsm').name")
T("seedDefaultRng()")
T("seedDefaultRng(1)")
T("seedDefaultRng(1.5)")
T("seedDefaultRng(seed=3)")
T("seedDefaultRng(1,2)")
for cls in ['PathSearcher','Process','ThreadedWriter']:
    C = getattr(U, cls)
    print("=====", cls, [b.__name__ for b in C.__mro__], "doc:", repr((C.__doc__ or '').strip()[:300]))
    for mn, mo in vars(C).items():
        if callable(mo):
            try: sig = str(inspect.signature(mo))
            except Exception: sig='?'
            print("   ", mn, sig, "|", repr((mo.__doc__ or '').strip()[:200]))
