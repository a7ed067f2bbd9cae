# cases where the 2x2 det (x,y) is a power of two, so the linear part is exact: isolate r's formula
import math, random, pickle, os
from common import *
from exact import exact_z, ulps
def n2(p): return (p[0]*p[0] + p[1]*p[1]) + p[2]*p[2]
fn = '/tmp/f6/det2.pkl'
if not os.path.exists(fn):
    rng = random.Random(44); out = []
    while len(out) < 300:
        ps, rs = case_z(rng, bits=5)
        a = [[pj[i] - ps[0][i] for i in range(3)] for pj in ps[1:]]
        det = a[0][0]*a[1][1] - a[1][0]*a[0][1]
        if det == 0 or math.frexp(abs(det))[0] != 0.5: continue
        ok, c, r = call(ps, rs, (0, 0, 0), (0, 0, 1))
        if ok: out.append((ps, rs, c, r))
    pickle.dump(out, open(fn, 'wb'))
cases = pickle.load(open(fn, 'rb'))
def lin(ps, rs):
    p1 = ps[0]; r1 = rs[0]; n1 = n2(p1)
    a = [[pj[i] - p1[i] for i in range(3)] for pj in ps[1:]]
    e0 = [0.5*(((r1*r1 - rj*rj) - n1) + n2(pj)) for pj, rj in zip(ps[1:], rs[1:])]
    e1 = [r1 - rj for rj in rs[1:]]
    g = [e1[j] - a[j][2] for j in range(2)]
    det = a[0][0]*a[1][1] - a[1][0]*a[0][1]
    X0 = (e0[0]*a[1][1] - e0[1]*a[0][1])/det; X1 = (g[0]*a[1][1] - g[1]*a[0][1])/det
    Y0 = (a[0][0]*e0[1] - a[1][0]*e0[0])/det; Y1 = (a[0][0]*g[1] - a[1][0]*g[0])/det
    return X0, X1, Y0, Y1
from fractions import Fraction as F
def roots_all(qa, qb, qc):
    d = qb*qb - 4*qa*qc
    if d < 0: return {}
    s = math.sqrt(d)
    R = {}
    R['std'] = ((-qb - s)/(2*qa), (-qb + s)/(2*qa))
    R['split'] = (-qb/(2*qa) - s/(2*qa), -qb/(2*qa) + s/(2*qa))
    R['vieta'] = ((2*qc)/(-qb + s), (2*qc)/(-qb - s))
    h = qb/(2*qa); R['norm'] = (-h - math.sqrt(h*h - qc/qa), -h + math.sqrt(h*h - qc/qa)) if h*h - qc/qa >= 0 else (math.nan, math.nan)
    b2 = qb/2; d2 = b2*b2 - qa*qc
    R['half'] = ((-b2 - math.sqrt(d2))/qa, (-b2 + math.sqrt(d2))/qa) if d2 >= 0 else (math.nan,)*2
    return R
cnt = {}; xyok = 0
for ps, rs, c, r in cases:
    X0, X1, Y0, Y1 = lin(ps, rs)
    for s in range(3):
        p = ps[s]; rj = rs[s]
        V0 = [X0, Y0, 0.0]; V1 = [X1, Y1, 1.0]
        # exact coefficients (the linear part is exact here)
        qa = F(X1)**2 + F(Y1)**2
        qb = 2*(F(X0)*F(X1) + F(Y0)*F(Y1)) - 2*(F(p[0])*F(X1) + F(p[1])*F(Y1) + F(p[2])) - 2*F(rj)
        qc = F(X0)**2 + F(Y0)**2 - 2*(F(p[0])*F(X0) + F(p[1])*F(Y0)) + F(p[0])**2 + F(p[1])**2 + F(p[2])**2 - F(rj)**2
        fa, fb, fc = float(qa), float(qb), float(qc)
        exact = (F(fa) == qa and F(fb) == qb and F(fc) == qc)
        for k, v in roots_all(fa, fb, fc).items():
            good = [x for x in v if x > 0]
            if not good: continue
            rr = min(good)
            key = (s, k, exact)
            cnt.setdefault(key, [0, 0]); cnt[key][1] += 1; cnt[key][0] += rr == r
    xr = X0 + X1*r; yr = Y0 + Y1*r
    xyok += (xr == c[0] and yr == c[1])
print('x,y from library r:', xyok, '/', len(cases))
for k in sorted(cnt): print(k, cnt[k])
