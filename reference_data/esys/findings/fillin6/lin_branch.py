# instrumented pieces of cand.py for the degenerate (qa ~ 0) branch study
import math
from cand import n2, dot
def parts(ps, rs, Q, N):
    L = math.sqrt(n2(N)); n = [x / L for x in N]
    P = [[p[i] - Q[i] for i in range(3)] for p in ps]
    if dot(n, P[0]) < 0: n = [-x for x in n]
    P1 = P[0]; r1 = rs[0]; n1 = n2(P1)
    a = [[Pj[i] - P1[i] for i in range(3)] for Pj in P[1:]]
    e0 = [0.5*(((n2(Pj) - n1) - rj*rj) + r1*r1) for Pj, rj in zip(P[1:], rs[1:])]
    e1 = [r1 - rj for rj in rs[1:]]
    A = [[a[j][0] - e1[j]*n[0], a[j][1] - e1[j]*n[1]] for j in range(2)]
    g = [e1[j]*n[2] - a[j][2] for j in range(2)]
    det = A[0][0]*A[1][1] - A[1][0]*A[0][1]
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
    return dict(n=n, P=P, V0=V0, V1=V1, R0=R0, R1=R1, qa=qa, qb=qb, qc=qc, det=det, g=g, A=A)
def finish(d, z, Q):
    ML = [d['V0'][i] + d['V1'][i]*z for i in range(3)]
    return [Q[i] + ML[i] for i in range(3)], dot(d['n'], ML)
