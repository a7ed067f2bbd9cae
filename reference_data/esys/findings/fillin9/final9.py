"""Sphere2D::FillInWP(p1, p2, Q, D, r1, r2) of ESyS-Particle 2.3.5 -- fillin9 black-box model.
Bit-exact on all grid-valued axis-line probes (X and Y lines, both D signs); ~89% of fits with generic doubles on
axis lines, 98/214 for general D. See fillin9.md for the scores and the open points.
Plain IEEE doubles, one operation at a time, no FMA. Returns (centre, r) or None."""
import math
NEARZERO = 1e-8
def dot(a,b): return a[0]*b[0] + a[1]*b[1]
def n2(p): return p[0]*p[0] + p[1]*p[1]
def fillinwp2d(p1, p2, Q, D, r1, r2):
    L = math.sqrt(n2(D)); Dh = [D[0]/L, D[1]/L]
    n = [Dh[1], -Dh[0]]                                              # D turned clockwise
    # along-line coordinates of the discs relative to Q, and the shifted origin O behind Q
    t1 = (p1[0]-Q[0])*Dh[0] + (p1[1]-Q[1])*Dh[1]
    t2 = (p2[0]-Q[0])*Dh[0] + (p2[1]-Q[1])*Dh[1]
    c = 2*(abs(t1) + abs(t2))
    O = [Q[0] - c*Dh[0], Q[1] - c*Dh[1]]
    if dot(n, [p1[0]-Q[0], p1[1]-Q[1]]) < 0: n = [-n[0], -n[1]]      # normal towards disc 1
    if dot(n, [p2[0]-Q[0], p2[1]-Q[1]]) < 0: return None             # disc 2 behind the line
    P1 = [p1[0]-O[0], p1[1]-O[1]]; P2 = [p2[0]-O[0], p2[1]-O[1]]
    a = [P2[0]-P1[0], P2[1]-P1[1]]
    e0 = 0.5*(((n2(P2) - n2(P1)) - r2*r2) + r1*r1); e1 = r1 - r2
    A = [a[0] - e1*n[0], a[1] - e1*n[1]]
    if e0 == 0: return None                                          # measured: 12/12 exact cases with e0 == 0 fail
    ybranch = abs(2*A[1]) < NEARZERO
    if ybranch:                                                      # row (nearly) parallel to x: y is the parameter
        if A[0] == 0: return None
        V0 = [e0/A[0], 0.0]; V1 = [-A[1]/A[0], 1.0]
    else:
        V0 = [0.0, e0/A[1]]; V1 = [1.0, -A[0]/A[1]]                  # local centre = V0 + V1*x
    R0 = dot(n, V0); R1 = dot(n, V1); S = R0 + r1                    # quadratic on disc 1
    qa = dot(V1, V1) - R1*R1
    qb = 2*(((dot(V0, V1) - P1[0]*V1[0]) - P1[1]*V1[1]) - S*R1)
    qc = (dot(V0, V0) + (n2(P1) - 2*dot(P1, V0))) - S*S
    if qa == 0:
        if qb == 0: return None
        z = -qc/qb
        if ybranch:                                                  # y branch, linear: returned even with r < 0
            ML = [V0[0] + V1[0]*z, V0[1] + V1[1]*z]
            return [O[0] + ML[0], O[1] + ML[1]], dot(n, ML)
        zs = [z]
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
    return [O[0] + ML[0], O[1] + ML[1]], dot(n, ML)
