# translation probes with 24-bit dyadic inputs (so p+T is exact)
import random
from common import *
rng = random.Random(2)
cases = []
while len(cases) < 200:
    ps, rs = case_z(rng, bits=24)
    ok, c, r = call(ps, rs, (0, 0, 0), (0, 0, 1))
    if ok: cases.append((ps, rs, c, r))
def cnt(name, f):
    nr = nc = nall = nok = 0
    for ps, rs, c, r in cases:
        (ok2, c2, r2), cexp, rexp = f(ps, rs, c, r)
        nok += ok2
        if not ok2: continue
        nr += r2 == rexp; e = [c2[i] == cexp[i] for i in range(3)]; nc += sum(e); nall += all(e) and r2 == rexp
    print(f"{name:40s} ok {nok} r {nr} coords {nc}/600 all {nall}")
for T in (1.0, 4.0, -8.0, 0.5):
    cnt(f"translate x by {T} with Q", lambda ps, rs, c, r: (call([[p[0]+T, p[1], p[2]] for p in ps], rs, (T, 0, 0), (0, 0, 1)), [c[0]+T, c[1], c[2]], r))
    cnt(f"translate x by {T} w/o Q", lambda ps, rs, c, r: (call([[p[0]+T, p[1], p[2]] for p in ps], rs, (0, 0, 0), (0, 0, 1)), [c[0]+T, c[1], c[2]], r))
    cnt(f"translate z by {T} with Q", lambda ps, rs, c, r: (call([[p[0], p[1], p[2]+T] for p in ps], rs, (0, 0, T), (0, 0, 1)), [c[0], c[1], c[2]+T], r))
    cnt(f"Q moved along x by {T}", lambda ps, rs, c, r: (call(ps, rs, (T, 0, 0), (0, 0, 1)), c, r))
