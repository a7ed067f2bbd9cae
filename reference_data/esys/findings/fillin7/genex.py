"""Exact-answer cases: centre (X,R) radius R on line y=0, discs at Pythagorean directions.
kkmode='pow2': kk = (v2+r2)-(v1+r1) a power of two (alpha, beta exact); 'any': no restriction.
writes /tmp/f7/ex_<mode>_<T>.pkl : list of (u1,v1,u2,v2,r1,r2,X,R,lib)"""
from f7 import *
import random, pickle, sys
trip = [(3,4,5),(4,3,5),(5,12,13),(12,5,13),(8,15,17),(15,8,17),(7,24,25),(24,7,25),(20,21,29),(21,20,29)]
def gen(mode, T, n, seed):
    random.seed(seed)
    out = []
    g = 2.0**-6
    tries = 0
    while len(out) < n and tries < 200000:
        tries += 1
        R = random.randint(8, 64)*g
        X = random.randint(-64, 64)*g
        ds = []
        for i in range(2):
            a, b, c = random.choice(trip)
            sa = random.choice((-1, 1)); sb = random.choice((-1, 1))
            m = random.randint(1, 6)
            L = c*m*2.0**-5           # R + r_i
            ri = L - R
            if ri <= 0.01: break
            u = X + sa*a*m*2.0**-5; v = R + sb*b*m*2.0**-5
            if v <= ri: break
            ds.append((u, v, ri))
        if len(ds) < 2: continue
        (u1, v1, r1), (u2, v2, r2) = ds
        kk = (v2 + r2) - (v1 + r1)
        if kk == 0: continue
        if mode == 'pow2':
            m_, e_ = math.frexp(abs(kk))
            if m_ != 0.5: continue
        e = exact(u1, v1, u2, v2, r1, r2)
        if not e: continue
        # the target must be the smaller-r root (library picks smaller r presumably)
        if abs(e[0][0] - R) > 1e-30 or abs(e[0][1] - X) > 1e-30: continue
        # other root must be not equal (skip double roots)
        if len(e) > 1 and abs(e[1][1]-e[0][1]) < 1e-3: continue
        o = lib(u1 + T, v1, u2 + T, v2, r1, r2, Q=(T, 0.0))
        out.append((u1, v1, u2, v2, r1, r2, X, R, o))
    return out
if __name__ == '__main__':
    mode = sys.argv[1]; T = float(sys.argv[2]); n = int(sys.argv[3])
    cs = gen(mode, T, n, 11)
    pickle.dump(cs, open('/tmp/f7/ex_%s_%g.pkl' % (mode, T), 'wb'))
    ok = sum(c[8][0] for c in cs)
    er = sum(c[8][0] and c[8][3] == c[7] for c in cs)
    ex = sum(c[8][0] and c[8][1] - T == c[6] for c in cs)
    print(mode, T, len(cs), 'ok', ok, 'r exact', er, 'x exact', ex)
