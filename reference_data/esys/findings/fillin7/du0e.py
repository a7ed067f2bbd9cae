"""du=0,u=0: try alpha via reciprocals, and W from other algebraic forms, on misfits of the naive W."""
from f7 import *
import pickle, itertools
sq = math.sqrt
cases = pickle.load(open('/tmp/f7/du0u0.pkl', 'rb'))
sc = {}
def add(k, c): sc[k] = sc.get(k, 0) + c
for u, v1, _, v2, r1, r2, o in cases:
    ok, x, y, r = o
    k1 = v1 + r1; k2 = v2 + r2; kk = k2 - k1
    n1 = v1*v1; n2 = v2*v2
    h = (n2 - r2*r2) - (n1 - r1*r1)
    c1 = n1 - r1*r1; c2 = n2 - r2*r2
    als = {'div': h/(2*kk), 'rec2': h*(1/(2*kk)), 'rec': 0.5*h*(1/kk), 'rec3': (h*(1/kk))/2, 'rec4': h*(0.5/kk)}
    for na, a in als.items():
        for ref in (1, 2):
            v, rr = (v1, r1) if ref == 1 else (v2, r2)
            W = (a+rr)*(a+rr) - (a-v)*(a-v)
            add((na, ref, 'sq'), W >= 0 and -sq(W) == x)
    # two-parabola: x^2 = (k1 c2 - k2 c1)/kk
    for nm, W in (('tp1', (k1*c2 - k2*c1)/kk), ('tp2', -(k2*c1 - k1*c2)/kk), ('tp3', (k2*c1 - k1*c2)/(k1 - k2)),
                  ('tp4', (c2/(2*k2) - c1/(2*k1))/(1/(2*k1) - 1/(2*k2))),
                  ('tp5', (c2/k2 - c1/k1)/(1/k1 - 1/k2))):
        add(nm, W >= 0 and -sq(W) == x)
    add('r==div', r == als['div']); add('r==rec2', r == als['rec2'])
for k, v in sorted(sc.items(), key=lambda t: -t[1]): print(k, v)
