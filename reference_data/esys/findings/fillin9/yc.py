"""Y-line (D = (0, sg)) candidate family: x free (= r), y solved; explicit intermediates."""
import math
def ycand(P1, P2, r1, r2, sg, qaf=0, Y1f=0, qbf=0, root=0, Y1=None, disc=2):
    # n = (1,0) (disc 1 at x>0)
    a = (P2[0]-P1[0], P2[1]-P1[1])
    e0 = 0.5*((((P2[0]*P2[0]+P2[1]*P2[1]) - (P1[0]*P1[0]+P1[1]*P1[1])) - r2*r2) + r1*r1)
    e1 = r1 - r2
    Ax = a[0] - e1; Ay = a[1]
    Y0 = e0/Ay
    if Y1 is None: Y1 = -Ax/Ay
    P, rq = (P2, r2) if disc==2 else (P1, r1)
    W = (-P[0], Y0 - P[1]); S = rq
    if qaf==0: qa = (1.0 + Y1*Y1) - 1.0
    elif qaf==1: qa = Y1*Y1
    qb = 2*(W[0] + W[1]*Y1) - 2*S
    qc = ((Y0*Y0) + ((P[0]*P[0]+P[1]*P[1]) - 2*(P[1]*Y0))) - S*S
    d = qb*qb - 4*qa*qc
    if d < 0: return None
    s = math.sqrt(d)
    xs = [(-qb - s)/(2*qa), (-qb + s)/(2*qa)]
    best=None
    for x in xs:
        if x > 0 and (best is None or x < best): best = x
    if best is None: return None
    return best, Y0 + Y1*best, dict(qa=qa,qb=qb,qc=qc,d=d,Y1=Y1,Y0=Y0)
