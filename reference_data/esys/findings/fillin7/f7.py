"""Shared helpers for fillin7 probes: oracle wrapper in the frame line y=0 (Q, D=e_x), exact solutions."""
import sys, math
sys.path.insert(0, '/work/main/reference_data/esys/findings/fillin')
from oracle import fillinwp2
from fractions import Fraction as F
import mpmath
mpmath.mp.prec = 300

def lib(u1, v1, u2, v2, r1, r2, Q=(0.0, 0.0), D=(1.0, 0.0)):
    """library call; discs given in absolute coords (u,v). returns (ok, x, y, r)"""
    ok, M, r = fillinwp2([u1, v1, 0.0], [u2, v2, 0.0], [Q[0], Q[1], 0.0], [D[0], D[1], 0.0], r1, r2)
    return ok, M[0], M[1], r

def exact(u1, v1, u2, v2, r1, r2):
    """all exact solutions (x, r) with r > 0 in frame line y=0, discs above; mpmath high precision."""
    m = mpmath.mpf
    u1, v1, u2, v2, r1, r2 = map(m, (u1, v1, u2, v2, r1, r2))
    k1 = v1 + r1; k2 = v2 + r2
    c1 = u1*u1 + v1*v1 - r1*r1; c2 = u2*u2 + v2*v2 - r2*r2
    A = k2 - k1; B = -2*(k2*u1 - k1*u2); C = k2*c1 - k1*c2
    sols = []
    if A == 0:
        xs = [-C/B]
    else:
        d = B*B - 4*A*C
        if d < 0: return []
        d = mpmath.sqrt(d); xs = [(-B - d)/(2*A), (-B + d)/(2*A)]
    for x in xs:
        r = (x*x - 2*u1*x + c1)/(2*k1)
        if r > 0: sols.append((r, x))
    return sorted(sols)

def ulps(a, e):
    return float((mpmath.mpf(a) - e)/mpmath.mpf(math.ulp(float(e)))) if e != 0 else float(a)
