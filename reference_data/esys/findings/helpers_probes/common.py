from esys.lsm import *; from esys.lsm.util import *; from esys.lsm.geometry import *
import sys
def T(expr, g=None):
    g = g if g is not None else sys._getframe(1).f_globals
    try:
        r = eval(expr, g)
        print(">>>", expr, "=>", repr(r), "| type:", type(r).__name__)
        return r
    except Exception as e:
        msg = str(e).replace("\n", "\n      ")
        print(">>>", expr, "!! %s: %s" % (type(e).__name__, msg))
def X(stmt, g=None):
    g = g if g is not None else sys._getframe(1).f_globals
    try:
        exec(stmt, g)
        print(">>>", stmt, "(ok)")
    except Exception as e:
        msg = str(e).replace("\n", "\n      ")
        print(">>>", stmt, "!! %s: %s" % (type(e).__name__, msg))
