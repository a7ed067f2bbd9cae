# symmetry probes: translation along / across the plane with Q, N sign, sphere swaps, scale
import random
from common import *
rng = random.Random(1)
cases = []
while len(cases) < 200:
    ps, rs = case_z(rng)
    ok, c, r = call(ps, rs, (0, 0, 0), (0, 0, 1))
    if ok: cases.append((ps, rs, c, r))
def cnt(name, f):
    nr = nc = nall = nok = 0
    for ps, rs, c, r in cases:
        out = f(ps, rs, c, r)
        if out is None: continue
        (ok2, c2, r2), cexp, rexp = out
        nok += ok2
        if not ok2: continue
        nr += r2 == rexp; e = [c2[i] == cexp[i] for i in range(3)]; nc += sum(e); nall += all(e) and r2 == rexp
    print(f"{name:40s} ok {nok} r {nr} coords {nc}/600 all {nall}")
for T in (1.0, 4.0, -8.0):
    cnt(f"translate x by {T} with Q", lambda ps, rs, c, r: (call([[p[0]+T, p[1], p[2]] for p in ps], rs, (T, 0, 0), (0, 0, 1)), [c[0]+T, c[1], c[2]], r))
    cnt(f"translate x by {T} w/o Q", lambda ps, rs, c, r: (call([[p[0]+T, p[1], p[2]] for p in ps], rs, (0, 0, 0), (0, 0, 1)), [c[0]+T, c[1], c[2]], r))
    cnt(f"translate z by {T} with Q", lambda ps, rs, c, r: (call([[p[0], p[1], p[2]+T] for p in ps], rs, (0, 0, T), (0, 0, 1)), [c[0], c[1], c[2]+T], r))
cnt("Q moved along plane only (1,0,0)", lambda ps, rs, c, r: (call(ps, rs, (1, 0, 0), (0, 0, 1)), c, r))
cnt("Q moved along plane only (0,1,0)", lambda ps, rs, c, r: (call(ps, rs, (0, 1, 0), (0, 0, 1)), c, r))
cnt("N = -z", lambda ps, rs, c, r: (call(ps, rs, (0, 0, 0), (0, 0, -1)), c, r))
cnt("N = 2z", lambda ps, rs, c, r: (call(ps, rs, (0, 0, 0), (0, 0, 2)), c, r))
cnt("mirror z (spheres below), N=z", lambda ps, rs, c, r: (call([[p[0], p[1], -p[2]] for p in ps], rs, (0, 0, 0), (0, 0, 1)), [c[0], c[1], -c[2]], r))
cnt("mirror z (spheres below), N=-z", lambda ps, rs, c, r: (call([[p[0], p[1], -p[2]] for p in ps], rs, (0, 0, 0), (0, 0, -1)), [c[0], c[1], -c[2]], r))
cnt("mirror x", lambda ps, rs, c, r: (call([[-p[0], p[1], p[2]] for p in ps], rs, (0, 0, 0), (0, 0, 1)), [-c[0], c[1], c[2]], r))
cnt("mirror y", lambda ps, rs, c, r: (call([[p[0], -p[1], p[2]] for p in ps], rs, (0, 0, 0), (0, 0, 1)), [c[0], -c[1], c[2]], r))
cnt("swap x,y", lambda ps, rs, c, r: (call([[p[1], p[0], p[2]] for p in ps], rs, (0, 0, 0), (0, 0, 1)), [c[1], c[0], c[2]], r))
for sw in ((0, 1, 2), (1, 0, 2), (0, 2, 1), (2, 1, 0), (1, 2, 0)):
    cnt(f"spheres order {sw}", lambda ps, rs, c, r: (call([ps[i] for i in sw], [rs[i] for i in sw], (0, 0, 0), (0, 0, 1)), c, r))
for k in (1, 3, -2):
    s = 2.0**k
    cnt(f"scale 2^{k}", lambda ps, rs, c, r: (call([[x*s for x in p] for p in ps], [x*s for x in rs], (0, 0, 0), (0, 0, 1)), [x*s for x in c], r*s))
# axis permutations: plane x or y
cnt("cyclic xyz->yzx, N=x", lambda ps, rs, c, r: (call([[p[2], p[0], p[1]] for p in ps], rs, (0, 0, 0), (1, 0, 0)), [c[2], c[0], c[1]], r))
cnt("cyclic, N=y", lambda ps, rs, c, r: (call([[p[1], p[2], p[0]] for p in ps], rs, (0, 0, 0), (0, 1, 0)), [c[1], c[2], c[0]], r))
