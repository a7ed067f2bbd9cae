"""du=0,u=0: quadratic-formula forms with unnormalised coefficients."""
from f7 import *
import pickle
sq = math.sqrt
cases = pickle.load(open('/tmp/f7/du0u0.pkl', 'rb'))
sc = {}
def add(k, c): sc[k] = sc.get(k, 0) + c
for u, v1, _, v2, r1, r2, o in cases:
    ok, x, y, r = o
    k1 = v1 + r1; k2 = v2 + r2; kk = k2 - k1
    c1 = v1*v1 - r1*r1; c2 = v2*v2 - r2*r2
    a = r
    for nm, (A, C) in {'tp': (kk, k2*c1 - k1*c2), 'tpn': (-kk, k1*c2 - k2*c1),
                       'p1': (1/(2*k1), c1/(2*k1) - a), 'p1b': (0.5/k1, 0.5*c1/k1 - a),
                       'p2': (1/(2*k2), c2/(2*k2) - a),
                       'np': (1/(2*k1) - 1/(2*k2), c1/(2*k1) - c2/(2*k2)),
                       'np2': (1/k1 - 1/k2, c1/k1 - c2/k2),
                       'k1': (1.0, c1 - 2*k1*a), 'k1b': (1.0, c1 - 2*a*k1), 'k1c': (1.0, c1 - a*(2*k1)),
                       'k1s': (2*k1, 2*k1*c1 - 4*k1*k1*a)}.items():
        d = -4*A*C
        if d < 0: continue
        s = sq(d)
        xs = sorted([(-s)/(2*A), s/(2*A)])
        add(nm + ' lo', xs[0] == x)
        add(nm + ' -s/2A', (-s)/(2*A) == x)
        add(nm + ' s/2A', (s)/(2*A) == x)
        add(nm + ' sqrt(-C/A)', -C/A >= 0 and -sq(-C/A) == x)
        add(nm + ' sqrt(C/A)', -C/A >= 0 and -sq(C/-A) == x)
for k, v in sorted(sc.items(), key=lambda t: -t[1])[:25]: print(k, v)
