"""global-coordinate 2D transplants of the 3D FillInWP recipe."""
import math
def dot(a,b): return a[0]*b[0] + a[1]*b[1]
def n2(p): return p[0]*p[0] + p[1]*p[1]

def wp2(p1, p2, Q, D, r1, r2, param=0, qdisc=2, rform=0, nform=0):
    """param: index of the free global coordinate (0 = x free, y solved; 1 = y free, x solved)."""
    L = math.sqrt(n2(D))
    if nform == 0: n = [-D[1]/L, D[0]/L]
    else: n = [D[1]/L, -D[0]/L]
    P1 = [p1[0]-Q[0], p1[1]-Q[1]]; P2 = [p2[0]-Q[0], p2[1]-Q[1]]
    if dot(n, P1) < 0: n = [-n[0], -n[1]]
    if dot(n, P2) < 0: return None
    a = [P2[0]-P1[0], P2[1]-P1[1]]
    e0 = 0.5*(((n2(P2) - n2(P1)) - r2*r2) + r1*r1)
    e1 = r1 - r2
    A = [a[0] - e1*n[0], a[1] - e1*n[1]]
    s = param; o = 1 - param         # solve coordinate o from free coordinate s
    if A[o] == 0: return None
    V0 = [0.0, 0.0]; V1 = [0.0, 0.0]
    V0[o] = e0/A[o]; V1[o] = -A[s]/A[o]; V1[s] = 1.0
    R0 = dot(n, V0); R1 = dot(n, V1)
    P, rq = (P2, r2) if qdisc == 2 else (P1, r1)
    W = [V0[0]-P[0], V0[1]-P[1]]; S = R0 + rq
    qa = dot(V1, V1) - R1*R1
    qb = 2*dot(W, V1) - 2*S*R1
    qc = (dot(V0, V0) + (n2(P) - 2*dot(P, V0))) - S*S
    if qa == 0:
        if qb == 0: return None
        zs = [-qc/qb]
    else:
        d = qb*qb - 4*qa*qc
        if not d >= 0: return None
        sq = math.sqrt(d); zs = [(-qb - sq)/(2*qa), (-qb + sq)/(2*qa)]
    best = None
    for z in zs:
        r = R0 + R1*z
        if r > 0 and (best is None or r < best[1]): best = (z, r)
    if best is None: return None
    z = best[0]
    ML = [V0[0] + V1[0]*z, V0[1] + V1[1]*z]
    M = [Q[0] + ML[0], Q[1] + ML[1]]
    r = dot(n, ML) if rform == 0 else best[1]
    return M, r
