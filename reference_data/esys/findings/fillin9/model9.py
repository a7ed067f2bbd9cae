"""fillin9 partial model of Sphere2D::FillInWP (NOT bit-exact): the 3D design transplanted with one row
(global x free, y solved by dividing by A.y), the quadratic on disc 1, and everything computed relative to
O = Q - c*Dhat with c = 2(|t1| + |t2|), t_i = (p_i - Q).Dhat  (c = 0 gives the plain transplant)."""
import math
def dot(a,b): return a[0]*b[0] + a[1]*b[1]
def n2(p): return p[0]*p[0] + p[1]*p[1]
def wp2(p1, p2, Q, D, r1, r2, cmode=1, qdisc=1):
    L = math.sqrt(n2(D)); Dh = [D[0]/L, D[1]/L]
    n = [-Dh[1], Dh[0]]
    if cmode:
        t1 = (p1[0]-Q[0])*Dh[0] + (p1[1]-Q[1])*Dh[1]; t2 = (p2[0]-Q[0])*Dh[0] + (p2[1]-Q[1])*Dh[1]
        c = 2*(abs(t1) + abs(t2))
        O = [Q[0] - c*Dh[0], Q[1] - c*Dh[1]]
    else: O = [Q[0], Q[1]]
    P1 = [p1[0]-O[0], p1[1]-O[1]]; P2 = [p2[0]-O[0], p2[1]-O[1]]
    QO = [Q[0]-O[0], Q[1]-O[1]]
    # side test relative to the line (through Q)
    s1 = dot(n, [p1[0]-Q[0], p1[1]-Q[1]]); s2 = dot(n, [p2[0]-Q[0], p2[1]-Q[1]])
    if s1 < 0: n = [-n[0], -n[1]]; s2 = -s2
    if s2 < 0: return None
    a = [P2[0]-P1[0], P2[1]-P1[1]]
    e0 = 0.5*(((n2(P2) - n2(P1)) - r2*r2) + r1*r1); e1 = r1 - r2
    h = 0.0     # O lies on the line (exactly so for axis lines); the line is taken through O
    A = [a[0] - e1*n[0], a[1] - e1*n[1]]
    if A[1] == 0 or not math.isfinite(A[1]): return None
    V0 = [0.0, e0/A[1]]; V1 = [1.0, -A[0]/A[1]]
    R0 = dot(n, V0) - h; R1 = dot(n, V1)
    P, rq = (P1, r1) if qdisc == 1 else (P2, r2)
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
        s = math.sqrt(d); zs = [(-qb - s)/(2*qa), (-qb + s)/(2*qa)]
    best = None
    for z in zs:
        r = R0 + R1*z
        if r > 0 and (best is None or r < best[1]): best = (z, r)
    if best is None: return None
    z = best[0]
    ML = [V0[0] + V1[0]*z, V0[1] + V1[1]*z]
    M = [O[0] + ML[0], O[1] + ML[1]]
    return M, dot(n, ML) - h
