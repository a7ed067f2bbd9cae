"""FillIn-style transplant: rows (p2-p1).M = e0 + e1 r and the line M.y = r (frame), Cramer with undivided
numerators, r-quadratic on disc 2 (or disc 1), M = N0/D + N1*r/D. Tested on exact-answer classes."""
from f7 import *
import pickle, itertools, collections
sq = math.sqrt
def fillwp(u1, v1, u2, v2, r1, r2, V):
    ref, ex, ey, lrow = V
    p1 = (u1, v1); p2 = (u2, v2)
    n1 = u1*u1 + v1*v1; n2 = u2*u2 + v2*v2
    ax = u2 - u1; ay = v2 - v1
    e0 = 0.5*((n2 - (r2*r2 - r1*r1)) - n1); e1 = r1 - r2
    # line row: c.M = f0 + f1 r, c = (0, 1), f0 = 0, f1 = 1
    cx, cy = (0.0, 1.0) if lrow == 0 else (0.0, -1.0)
    f0 = 0.0; f1 = 1.0 if lrow == 0 else -1.0
    Dt = ax*cy - ay*cx; DD = Dt*Dt
    N0x = e0*cy - ay*f0; N0y = ax*f0 - e0*cx
    N1x = e1*cy - ay*f1; N1y = ax*f1 - e1*cx
    P = p2 if ref == 2 else p1; nP = n2 if ref == 2 else n1; rP = r2 if ref == 2 else r1
    qa = N1x*N1x/DD + N1y*N1y/DD - 1.0
    qb = 2.0*(N0x*N1x + N0y*N1y)/DD - 2.0*(P[0]*N1x + P[1]*N1y)/Dt - 2.0*rP
    qc = (N0x*N0x + N0y*N0y)/DD + (nP - 2.0*(P[0]*N0x + P[1]*N0y)/Dt) - rP*rP
    disc = qb*qb - 4.0*qa*qc
    if not disc >= 0: return None
    s = sq(disc)
    rs = [(-qb - s)/(2.0*qa), (-qb + s)/(2.0*qa)]
    rs = [r for r in rs if r > 0]
    if not rs: return None
    r = min(rs)
    if ex == 0: x = N0x/Dt + N1x*r/Dt
    elif ex == 1: x = N0x/Dt + (N1x/Dt)*r
    else: x = (N0x + N1x*r)/Dt
    return r, x
if __name__ == '__main__':
    allc = pickle.load(open('/tmp/f7/ex2.pkl', 'rb'))
    for V in itertools.product((1, 2), (0, 1, 2), (0,), (0, 1)):
        out = []
        for cl in ('a', 'none', 'ab'):
            cnt = collections.Counter()
            for c in allc[cl][:300]:
                u1, v1, u2, v2, r1, r2, X, R, o = c
                try: res = fillwp(u1, v1, u2, v2, r1, r2, V)
                except ZeroDivisionError: res = None
                if res is None: cnt['none'] += 1; continue
                cnt['r'] += res[0] == o[3]; cnt['x'] += res[1] == o[1]
            out.append((cl, dict(cnt)))
        print(V, out)
