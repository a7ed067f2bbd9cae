"""Candidate recipes in frame coords (Q=0, D=e_x). each returns (x, r) or None."""
import math
sq = math.sqrt
def pick(xs, al, be, rfun=None):
    out = []
    for x in xs:
        r = al + be*x if rfun is None else rfun(x)
        if r > 0: out.append((r, x))
    return min(out) if out else None

def naive(u1, v1, u2, v2, r1, r2, ref=1, hform=0):
    n1 = u1*u1 + v1*v1; n2 = u2*u2 + v2*v2
    k1 = v1 + r1; k2 = v2 + r2; kk = k2 - k1
    h = (n2 - r2*r2) - (n1 - r1*r1) if hform == 0 else (n2 - (r2*r2 - r1*r1)) - n1
    al = h/(2*kk); be = -(u2 - u1)/kk
    u, v, rr = (u1, v1, r1) if ref == 1 else (u2, v2, r2)
    A = 1 + be*be - be*be
    Ex = -u; Ey = al - v
    B = 2*(Ex*1 + Ey*be) - 2*be*(al + rr)
    C = Ex*Ex + Ey*Ey - (al + rr)*(al + rr)
    d = B*B - 4*A*C
    if d < 0: return None
    s = sq(d)
    return pick([(-B - s)/(2*A), (-B + s)/(2*A)], al, be)

def twopar(u1, v1, u2, v2, r1, r2):
    k1 = v1 + r1; k2 = v2 + r2; kk = k2 - k1
    c1 = u1*u1 + v1*v1 - r1*r1; c2 = u2*u2 + v2*v2 - r2*r2
    A = kk; B = -2*(k2*u1 - k1*u2); C = k2*c1 - k1*c2
    d = B*B - 4*A*C
    if d < 0: return None
    s = sq(d)
    h = c2 - c1
    al = h/(2*kk); be = -(u2 - u1)/kk
    return pick([(-B - s)/(2*A), (-B + s)/(2*A)], al, be)
