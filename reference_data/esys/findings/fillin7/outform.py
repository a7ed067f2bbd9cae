"""output formed relative to a disc: M = p + (E + x F), E = (Q + al n) - p, F = D + be n; r = M.y."""
from f7 import *
import pickle, itertools, collections
sq = math.sqrt
def run(c, ref, qref, oform):
    u1, v1, u2, v2, r1, r2 = c[:6]
    n1 = u1*u1 + v1*v1; n2 = u2*u2 + v2*v2
    k1 = v1 + r1; k2 = v2 + r2; kk = k2 - k1
    h = (n2 - r2*r2) - (n1 - r1*r1)
    al = h/(2*kk); be = -(u2 - u1)/kk
    u, v, rr = (u1, v1, r1) if qref == 1 else (u2, v2, r2)
    Ex = 0.0 - u; Ey = al - v
    A = 1 + be*be - be*be
    B = 2*(Ex + Ey*be) - 2*be*(al + rr)
    C = Ex*Ex + Ey*Ey - (al + rr)*(al + rr)
    d = B*B - 4*A*C
    if d < 0: return None
    s = sq(d)
    out = []
    for x in ((-B - s)/(2*A), (-B + s)/(2*A)):
        rin = al + be*x
        if oform == 0: My = v + (Ey + x*be); Mx = u + (Ex + x)
        elif oform == 1: My = (v + Ey) + x*be; Mx = (u + Ex) + x
        elif oform == 2: My = rin; Mx = x
        elif oform == 3: My = v + (Ey + x*be); Mx = x
        out.append((rin, My, Mx))
    out = [t for t in out if t[0] > 0]
    if not out: return None
    t = min(out)
    return t[1], t[2]
allc = pickle.load(open('/tmp/f7/ex2.pkl', 'rb'))
for qref, oform in itertools.product((1, 2), (0, 1, 2, 3)):
    sc = []
    for cl in ('a', 'none', 'ab'):
        nr = nx = 0
        for c in allc[cl][:300]:
            o = c[8]
            res = run(c, 0, qref, oform)
            if res is None: continue
            nr += res[0] == o[3]; nx += res[1] == o[1]
        sc.append((nr, nx))
    print(qref, oform, sc)
