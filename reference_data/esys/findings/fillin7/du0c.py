"""du=0,u=0: W = (a+r1)^2 - (b-v1)^2 with a, b from different alpha formulas."""
from f7 import *
import pickle, itertools
sq = math.sqrt
cases = pickle.load(open('/tmp/f7/du0u0.pkl', 'rb'))
def alphas(u1, v1, u2, v2, r1, r2):
    n1 = u1*u1 + v1*v1; n2 = u2*u2 + v2*v2
    k1 = v1 + r1; k2 = v2 + r2
    out = {}
    hs = {'hA': (n2 - r2*r2) - (n1 - r1*r1), 'hB': (n2 - n1) - (r2*r2 - r1*r1), 'hC': (n2 - (r2*r2 - r1*r1)) - n1,
          'hD': ((r1*r1 - r2*r2) - n1) + n2, 'hE': (n2 - n1) + (r1*r1 - r2*r2), 'hF': n2 - n1 - r2*r2 + r1*r1}
    ks = {'kA': k2 - k1, 'kB': (v2 - v1) + (r2 - r1), 'kC': (v2 - v1) - (r1 - r2)}
    for (hn, h), (kn, kk) in itertools.product(hs.items(), ks.items()):
        if kk == 0: continue
        out[hn+kn+'1'] = h/(2*kk)
        out[hn+kn+'2'] = 0.5*h/kk
        out[hn+kn+'3'] = (0.5*h)/kk
        out[hn+kn+'4'] = h/kk/2
        out[hn+kn+'5'] = h/(kk+kk)
    return out
score = {}
for u, v1, _, v2, r1, r2, o in cases:
    ok, x, y, r = o
    al = alphas(u, v1, u, v2, r1, r2)
    for (na, a), (nb, b) in itertools.product(al.items(), repeat=2):
        for ref in (0, 1):
            rr, v = (r1, v1) if ref == 0 else (r2, v2)
            W = (a+rr)*(a+rr) - (b-v)*(b-v)
            key = (na, nb, ref)
            score[key] = score.get(key, 0) + (W >= 0 and -sq(W) == x)
    
best = sorted(score.items(), key=lambda t: -t[1])
for k, v in best[:15]: print(k, v)
# r match per alpha
rs = {}
for u, v1, _, v2, r1, r2, o in cases:
    for na, a in alphas(u, v1, u, v2, r1, r2).items(): rs[na] = rs.get(na, 0) + (a == o[3])
print(sorted(rs.items(), key=lambda t: -t[1])[:10])
