"""cases with X = 0 and |beta| large: library r error vs candidate r-quadratic forms."""
from f7 import *
import pickle, itertools
from rquad import rq
cs = pickle.load(open('/tmp/f7/x0.pkl', 'rb'))
for c in cs:
    u1, v1, u2, v2, r1, r2, X, R, o = c
    kk = (v2+r2)-(v1+r1); be = -(u2-u1)/kk
    if abs(be) < 1.5: continue
    vals = collections = {}
    line = []
    for V in itertools.product((1, 2), range(6), range(5), range(3)):
        try: rr = rq(c, *V)
        except ZeroDivisionError: rr = None
        if rr is not None: vals.setdefault((rr - R)/2**-52, []).append(V)
    print('lib dr/2^-52 = %+.2f  be=%.3f  x=%g' % ((o[3]-R)/2**-52, be, o[1]), ' cand:', sorted((round(k, 2), len(v)) for k, v in vals.items()))
