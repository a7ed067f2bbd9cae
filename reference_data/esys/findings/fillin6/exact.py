# exact (high-precision) tangent sphere for the z=0 plane, spheres above: centre (x, y, r)
from fractions import Fraction as F
from decimal import Decimal, getcontext
import math
getcontext().prec = 80
def exact_z(ps, rs):
    P = [[F(x) for x in p] for p in ps]; R = [F(x) for x in rs]
    # sphere i: x^2+y^2 - 2 xi x - 2 yi y + (|pi|^2 - ri^2) = 2 r (zi + ri)
    c = [P[i][0]**2 + P[i][1]**2 + P[i][2]**2 - R[i]**2 for i in range(3)]
    k = [P[i][2] + R[i] for i in range(3)]
    # rows j: 2(xj-x1) x + 2(yj-y1) y + 2 r (kj-k1) = cj - c1
    A = []; 
    for j in (1, 2):
        A.append((2*(P[j][0]-P[0][0]), 2*(P[j][1]-P[0][1]), 2*(k[j]-k[0]), c[j]-c[0]))
    (a1, b1, g1, h1), (a2, b2, g2, h2) = A
    det = a1*b2 - a2*b1
    if det == 0: return None
    X0 = (h1*b2 - h2*b1)/det; X1 = -(g1*b2 - g2*b1)/det
    Y0 = (a1*h2 - a2*h1)/det; Y1 = -(a1*g2 - a2*g1)/det
    # sphere 1: (X)^2+(Y)^2 - 2x1 X - 2 y1 Y + c1 - 2 r k1 = 0
    qa = X1**2 + Y1**2
    qb = 2*X0*X1 + 2*Y0*Y1 - 2*P[0][0]*X1 - 2*P[0][1]*Y1 - 2*k[0]
    qc = X0**2 + Y0**2 - 2*P[0][0]*X0 - 2*P[0][1]*Y0 + c[0]
    disc = qb*qb - 4*qa*qc
    if disc < 0: return None
    sd = Decimal(disc.numerator).sqrt() / Decimal(disc.denominator).sqrt()
    roots = []
    for s in (-1, 1):
        if qa == 0: continue
        rr = (Decimal(-qb.numerator)/Decimal(qb.denominator) + s*sd) / (Decimal(2*qa.numerator)/Decimal(qa.denominator))
        roots.append(rr)
    roots = [x for x in roots if x > 0]
    if not roots: return None
    r = min(roots)
    X = Decimal(X0.numerator)/Decimal(X0.denominator) + Decimal(X1.numerator)/Decimal(X1.denominator)*r
    Y = Decimal(Y0.numerator)/Decimal(Y0.denominator) + Decimal(Y1.numerator)/Decimal(Y1.denominator)*r
    return (float(X), float(Y), float(r)), (X, Y, r)

def ulps(a, b):
    if a == b: return 0
    return abs(a - b) / math.ulp(max(abs(a), abs(b)))
