"""model9 with selectable qb / qc / qa forms (shifted origin O = Q - 2(|t1|+|t2|) Dhat, quadratic on disc qdisc)"""
import math
def dot(a,b): return a[0]*b[0] + a[1]*b[1]
def n2(p): return p[0]*p[0] + p[1]*p[1]
def wp2(p1, p2, Q, D, r1, r2, bf=0, cf=0, af=0, qdisc=1, cmode=1, rf=0, of=0, mf=0):
    L = math.sqrt(n2(D)); Dh = [D[0]/L, D[1]/L]
    n = [-Dh[1], Dh[0]]
    t1 = (p1[0]-Q[0])*Dh[0] + (p1[1]-Q[1])*Dh[1]; t2 = (p2[0]-Q[0])*Dh[0] + (p2[1]-Q[1])*Dh[1]
    c = 2*(abs(t1) + abs(t2)) if cmode else 0.0
    O = [Q[0] - c*Dh[0], Q[1] - c*Dh[1]]
    if dot(n, [p1[0]-Q[0], p1[1]-Q[1]]) < 0: n = [-n[0], -n[1]]
    if dot(n, [p2[0]-Q[0], p2[1]-Q[1]]) < 0: return None
    P1 = [p1[0]-O[0], p1[1]-O[1]]; P2 = [p2[0]-O[0], p2[1]-O[1]]
    a = [P2[0]-P1[0], P2[1]-P1[1]]
    e0 = 0.5*(((n2(P2) - n2(P1)) - r2*r2) + r1*r1); e1 = r1 - r2
    A = [a[0] - e1*n[0], a[1] - e1*n[1]]
    if A[1] == 0 or not math.isfinite(A[1]): return None
    V0 = [0.0, e0/A[1]]; V1 = [1.0, -A[0]/A[1]]
    R0 = dot(n, V0); R1 = dot(n, V1)
    P, rq = (P1, r1) if qdisc == 1 else (P2, r2)
    W = [V0[0]-P[0], V0[1]-P[1]]; S = R0 + rq
    if af == 0: qa = dot(V1, V1) - R1*R1
    else: qa = (V1[0]*V1[0] - R1*R1) + V1[1]*V1[1]
    if bf == 0: qb = 2*dot(W, V1) - 2*S*R1
    elif bf == 1: qb = (2*dot(V0, V1) - 2*dot(P, V1)) - 2*S*R1
    elif bf == 2: qb = 2*(dot(V0, V1) - dot(P, V1)) - 2*S*R1
    elif bf == 3: qb = 2*((dot(V0, V1) - dot(P, V1)) - S*R1)
    elif bf == 4: qb = 2*(dot(V0, V1) - dot(P, V1) - S*R1)
    elif bf == 5: qb = 2*dot(V0, V1) - (2*dot(P, V1) + 2*S*R1)
    if cf == 0: qc = (dot(V0, V0) + (n2(P) - 2*dot(P, V0))) - S*S
    elif cf == 1: qc = dot(W, W) - S*S
    if qa == 0:
        if qb == 0: return None
        zs = [-qc/qb]
    else:
        d = qb*qb - 4*qa*qc
        if not d >= 0: return None
        s = math.sqrt(d)
        if rf == 0: zs = [(-qb - s)/(2*qa), (-qb + s)/(2*qa)]
        elif rf == 1: zs = [(-qb/2 - s/2)/qa, (-qb/2 + s/2)/qa]
        elif rf == 2:
            q = -0.5*(qb + math.copysign(s, qb)); zs = [q/qa, qc/q] if q != 0 else [0.0, 0.0]
            zs.sort()
    best = None
    for z in zs:
        r = R0 + R1*z
        if r > 0 and (best is None or r < best[1]): best = (z, r)
    if best is None: return None
    z = best[0]
    ML = [V0[0] + V1[0]*z, V0[1] + V1[1]*z]
    if mf == 0: M = [O[0] + ML[0], O[1] + ML[1]]
    else: M = [(O[0] + V0[0]) + V1[0]*z, (O[1] + V0[1]) + V1[1]*z]
    rr = dot(n, ML) if of == 0 else best[1]
    return M, rr
