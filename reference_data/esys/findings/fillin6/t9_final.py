# final_wp3d.py against the library on fresh random families (decision and every output bit)
import random, collections, math
from common import oracle
from final_wp3d import fillinwp
random.seed(12)
def unit(): 
    d = [random.gauss(0, 1) for _ in range(3)]; L = math.sqrt(sum(x*x for x in d)); return [x/L for x in d]
def check(fam, ps, rs, Q, N, st):
    ok, c, r = oracle.fillinwp3(ps[0], ps[1], ps[2], Q, N, *rs)
    o = fillinwp(ps, rs, Q, N)
    s = st[fam]; s['n'] += 1; s['lib_ok'] += ok; s['dec'] += ok == (o is not None)
    if ok and o: s['bit'] += o[1] == r and all(o[0][i] == c[i] for i in range(3))
st = collections.defaultdict(collections.Counter)
BOXES = [((0.0, 0.0, 0.0), (10.0, 20.0, 10.0)), ((-1.5, 0.0, 2.0), (3.5, 4.0, 7.25)), ((0.1, -0.3, 0.7), (2.9, 3.3, 5.1))]
for it in range(3000):
    lo, hi = random.choice(BOXES); k = random.randrange(3); side = random.randrange(2)
    Q = list(lo if side == 0 else hi); N = [0.0]*3; N[k] = 1.0 if side == 0 else -1.0
    if random.random() < 0.3: N[k] = -N[k]                    # the sign does not matter
    inward = 1.0 if side == 0 else -1.0
    # a target sphere touching the wall, three neighbours touching it, clear of the wall (packer-like)
    rr = random.uniform(0.1, 0.5)
    M = [random.uniform(lo[i] + 1, hi[i] - 1) for i in range(3)]; M[k] = Q[k] + inward*rr
    ps = []; rs = []
    while len(ps) < 3:
        rj = random.uniform(0.1, 0.5); u = unit(); p = [M[i] + (rr + rj)*u[i] for i in range(3)]
        if (p[k] - Q[k])*inward > rj: ps.append(p); rs.append(rj)
    if random.random() < 0.2: rs = [rs[0]]*3                  # equal radii
    check('packer axis', ps, rs, Q, N, st)
    # same with one neighbour cut by the wall or on the far side
    ps2 = [list(p) for p in ps]; j = random.randrange(3); ps2[j][k] = Q[k] + inward*random.uniform(-0.3, 0.3)
    check('axis, one sphere cut/behind', ps2, rs, Q, N, st)
    # general normal, random spheres
    Ng = [random.gauss(0, 1) for _ in range(3)]; Qg = [random.uniform(-1, 1) for _ in range(3)]
    psg = [[random.uniform(-1.5, 1.5) for _ in range(3)] for _ in range(3)]; rsg = [random.uniform(0.05, 0.6) for _ in range(3)]
    check('general N', psg, rsg, Qg, Ng, st)
    # general normal, packer-like (target sphere touching the plane)
    n = unit(); Qg = [random.uniform(-2, 2) for _ in range(3)]; rr = random.uniform(0.1, 0.5)
    t1 = unit(); M = [Qg[i] + rr*n[i] + 0.7*(t1[i] - n[i]*sum(t1[m]*n[m] for m in range(3))) for i in range(3)]
    ps = []; rs = []
    while len(ps) < 3:
        rj = random.uniform(0.1, 0.5); u = unit(); p = [M[i] + (rr + rj)*u[i] for i in range(3)]
        if sum((p[i] - Qg[i])*n[i] for i in range(3)) > rj: ps.append(p); rs.append(rj)
    check('general N packer', ps, rs, Qg, [x*random.choice((1, -1, 3)) for x in n], st)
    # degenerate: equal radii resting on the wall (tops level: qa = 0 for N = z)
    rr = random.uniform(0.1, 0.5); ps = []
    for _ in range(3):
        p = [random.uniform(lo[i] + 1, lo[i] + 2.5) for i in range(3)]; p[k] = lo[k] + rr; ps.append(p)
    Nd = [0.0]*3; Nd[k] = 1.0
    check('equal radii on the wall, axis %s' % 'xyz'[k], ps, [rr]*3, list(lo), Nd, st)
for f, s in st.items(): print(f'{f:34s}', dict(s))
