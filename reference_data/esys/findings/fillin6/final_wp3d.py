"""Sphere3D::FillInWP(p1,p2,p3, Q,N, r1,r2,r3) of ESyS-Particle 2.3.x, restated operation for
operation (black-box fit, fillin6.md). Plain IEEE doubles, one operation at a time, no FMA.
Returns (centre, r) or None where the library returns false."""
import math

def n2(p): return (p[0]*p[0] + p[1]*p[1]) + p[2]*p[2]
def dot(a, b): return (a[0]*b[0] + a[1]*b[1]) + a[2]*b[2]

def fillinwp(ps, rs, Q, N):
    L = math.sqrt(n2(N))
    n = [N[0] / L, N[1] / L, N[2] / L]
    P = [[p[i] - Q[i] for i in range(3)] for p in ps]          # everything relative to Q
    if dot(n, P[0]) < 0: n = [-n[0], -n[1], -n[2]]             # normal towards sphere 1
    if dot(n, P[1]) < 0 or dot(n, P[2]) < 0: return None       # spheres 2, 3 on the other side: false
    P1 = P[0]; r1 = rs[0]; n1 = n2(P1)
    a = [[Pj[i] - P1[i] for i in range(3)] for Pj in P[1:]]
    e0 = [0.5*(((n2(Pj) - n1) - rj*rj) + r1*r1) for Pj, rj in zip(P[1:], rs[1:])]
    e1 = [r1 - rj for rj in rs[1:]]
    # rows a_j.M = e0_j + e1_j r with r = n.M: (a_j.x - e1_j n.x) x + (a_j.y - e1_j n.y) y = e0_j + (e1_j n.z - a_j.z) z
    A = [[a[j][0] - e1[j]*n[0], a[j][1] - e1[j]*n[1]] for j in range(2)]
    g = [e1[j]*n[2] - a[j][2] for j in range(2)]
    det = A[0][0]*A[1][1] - A[1][0]*A[0][1]
    if det == 0 or not math.isfinite(det): return None        # (0/0 or x/0 in the library)
    X0 = (e0[0]*A[1][1] - e0[1]*A[0][1]) / det
    X1 = (g[0]*A[1][1] - g[1]*A[0][1]) / det
    Y0 = (A[0][0]*e0[1] - A[1][0]*e0[0]) / det
    Y1 = (A[0][0]*g[1] - A[1][0]*g[0]) / det
    V0 = [X0, Y0, 0.0]; V1 = [X1, Y1, 1.0]                     # local centre = V0 + V1 z
    R0 = dot(n, V0); R1 = dot(n, V1)                           # r = R0 + R1 z
    p3 = P[2]; r3 = rs[2]
    W = [V0[0] - p3[0], V0[1] - p3[1], V0[2] - p3[2]]
    S = R0 + r3
    qa = dot(V1, V1) - R1*R1
    qb = 2*dot(W, V1) - 2*S*R1
    qc = (dot(V0, V0) + (n2(p3) - 2*dot(p3, V0))) - S*S
    if qa == 0:
        if qb == 0: return None                                # not measured
        zs = [-qc / qb]
    else:
        d = qb*qb - 4*qa*qc
        if not d >= 0: return None
        s = math.sqrt(d)
        zs = [(-qb - s) / (2*qa), (-qb + s) / (2*qa)]
    best = None
    for z in zs:                                               # smaller positive r; a tie keeps the first
        r = R0 + R1*z
        if r > 0 and (best is None or r < best[1]): best = (z, r)
    if best is None: return None
    z = best[0]
    ML = [V0[0] + V1[0]*z, V0[1] + V1[1]*z, V0[2] + V1[2]*z]
    M = [Q[0] + ML[0], Q[1] + ML[1], Q[2] + ML[2]]
    return M, dot(n, ML)                                       # the reported r is n . (local centre)

if __name__ == "__main__":
    import collections
    L_ = [l.split() for l in open('/work/main/reference_data/esys/findings/fillin/fillinwp3d_vectors.txt') if not l.startswith('#')]
    st = collections.Counter()
    for t in L_:
        v = [float.fromhex(x) for x in t[1:]]
        ps = [v[0:3], v[3:6], v[6:9]]; Q = v[9:12]; N = v[12:15]; rs = v[15:18]; lok = int(v[18]); lc = v[19:22]; lr = v[22]
        o = fillinwp(ps, rs, Q, N)
        st['cases'] += 1; st['decision'] += (o is not None) == bool(lok)
        if lok and o:
            st['both ok'] += 1; st['r bit'] += o[1] == lr
            st['all bit'] += o[1] == lr and all(o[0][i] == lc[i] for i in range(3))
    print(dict(st))
