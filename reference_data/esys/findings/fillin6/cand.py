# the candidate recipe for Sphere3D::FillInWP (general normal), one IEEE op at a time
import math
def n2(p): return (p[0]*p[0] + p[1]*p[1]) + p[2]*p[2]
def dot(a, b): return (a[0]*b[0] + a[1]*b[1]) + a[2]*b[2]
def fillinwp(ps, rs, Q, N, opt={}):
    ropt = opt.get('r', 'local')
    nopt = opt.get('n', 'div')
    L = math.sqrt(n2(N))
    n = [x / L for x in N] if nopt == 'div' else [x * (1.0 / L) for x in N]
    P = [[p[i] - Q[i] for i in range(3)] for p in ps]
    if dot(n, P[0]) < 0: n = [-x for x in n]
    if opt.get('side', True) and (dot(n, P[1]) < 0 or dot(n, P[2]) < 0): return None
    P1 = P[0]; r1 = rs[0]; n1 = n2(P1)
    a = [[Pj[i] - P1[i] for i in range(3)] for Pj in P[1:]]
    e0 = [0.5*(((n2(Pj) - n1) - rj*rj) + r1*r1) for Pj, rj in zip(P[1:], rs[1:])]
    e1 = [r1 - rj for rj in rs[1:]]
    A = [[a[j][0] - e1[j]*n[0], a[j][1] - e1[j]*n[1]] for j in range(2)]
    g = [e1[j]*n[2] - a[j][2] for j in range(2)]
    det = A[0][0]*A[1][1] - A[1][0]*A[0][1]
    if det == 0 or not math.isfinite(det): return None
    X0 = (e0[0]*A[1][1] - e0[1]*A[0][1])/det; X1 = (g[0]*A[1][1] - g[1]*A[0][1])/det
    Y0 = (A[0][0]*e0[1] - A[1][0]*e0[0])/det; Y1 = (A[0][0]*g[1] - A[1][0]*g[0])/det
    V0 = [X0, Y0, 0.0]; V1 = [X1, Y1, 1.0]
    R0 = dot(n, V0); R1 = dot(n, V1)
    p3 = P[2]; r3 = rs[2]
    W = [V0[i] - p3[i] for i in range(3)]
    S = R0 + r3
    qa = dot(V1, V1) - R1*R1
    qb = 2*dot(W, V1) - 2*S*R1
    qc = (dot(V0, V0) + (n2(p3) - 2*dot(p3, V0))) - S*S
    d = qb*qb - 4*qa*qc
    if not d >= 0: return None
    s = math.sqrt(d)
    if qa == 0: return None
    zs = [(-qb - s)/(2*qa), (-qb + s)/(2*qa)]
    best = None
    ch = opt.get('choose', 'minR')
    for z in zs:
        if ch == 'minlocal': r = dot(n, [V0[i] + V1[i]*z for i in range(3)])
        else: r = R0 + R1*z
        if r > 0 and (best is None or (ch != 'first' and r < best[1])): best = (z, r)
    if best is None: return None
    z, r = best
    ML = [V0[i] + V1[i]*z for i in range(3)]
    M = [Q[i] + ML[i] for i in range(3)]
    if ropt == 'local': r = dot(n, ML)
    elif ropt == 'global': r = dot(n, [M[i] - Q[i] for i in range(3)])
    elif ropt == 'local2': r = n[0]*ML[0] + (n[1]*ML[1] + n[2]*ML[2])
    elif ropt == 'local3': r = (n[0]*ML[0] + n[2]*ML[2]) + n[1]*ML[1]
    return M, r
