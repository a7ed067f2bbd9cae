"""global recipe with a shifted origin O = Q + c*D (c in {+1,-1, +-D/|D|}) ."""
import math
from cand import wp2
def wp2o(p1, p2, Q, D, r1, r2, c=1.0, unit=True, **kw):
    L = math.sqrt(D[0]*D[0] + D[1]*D[1])
    d = [D[0]/L, D[1]/L] if unit else list(D)
    O = [Q[0] + c*d[0], Q[1] + c*d[1]]
    res = wp2(p1, p2, O, D, r1, r2, **kw)
    return res
