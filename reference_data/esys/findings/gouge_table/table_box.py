# The main table's box at CircularNeighbourTable's constructor (ctor_cases.txt, from ctor.gdb on
# vdeck.py) against formulas in the layout's arithmetic (gouge.md §2.2-2.3, plan.py).
# ctor_cases.txt: x0 x1 y1 z1 R(=padRadius, the largest radius) then the traced box, spacing, border.
import math
from plan import plan
s3 = math.sqrt(3.0)
cases = []
for l in open('ctor_cases.txt'):
    a = l.split(); x0, x1, y1, z1, r = map(float, a[:5])
    bb = eval(l[l.index('['):l.index(']') + 1])
    cases.append((x0, x1, y1, z1, r, bb))
X = {"X' - R = ((((x0+R)+2R(nI-1))+R)+R+R)-R": lambda x0, lo, r, ni, nk: ((((x0 + r) + 2 * r * (ni - 1)) + r) + r + r) - r,
     "(((x0+R)+2R(nI-1))+R)+R": lambda x0, lo, r, ni, nk: (((x0 + r) + 2 * r * (ni - 1)) + r) + r,
     "((x0+R)+(2nI)R)": lambda x0, lo, r, ni, nk: (x0 + r) + (2 * ni) * r}
Z = {"Z' = ((z0+R)+((nK-1)+1/3)*S3*R)+R": lambda r, nk: ((0.0 + r) + ((nk - 1) + 1.0 / 3.0) * s3 * r) + r,
     "((z0+R)+((nK-1)*h + h/3))+R, h = S3*R": lambda r, nk: ((0.0 + r) + ((nk - 1) * (s3 * r) + (s3 * r) / 3)) + r}
ok = {k: 0 for k in list(X) + list(Z) + ['lo', 'B(N)', 'spacing 4 minR', 'border 2.1 R']}
for x0, x1, y1, z1, r, bb in cases:
    ni, nj, nk, lo, xm, yt, zm = plan(x0, x1, y1, z1, r)
    for k, f in X.items(): ok[k] += f(x0, lo, r, ni, nk) == bb[3]
    for k, f in Z.items(): ok[k] += f(r, nk) == bb[5]
    ok['lo'] += bb[0] == lo and bb[1] == 0.0 and bb[2] == 0.0
    ok['B(N)'] += bb[4] == yt
for l in open('ctor_cases.txt'):
    sp = float(l.split(' sp ')[1].split()[0]); bd = float(l.split(' border ')[1])
    r = float(l.split()[4])
    ok['spacing 4 minR'] += sp == 4 * 0.2
    ok['border 2.1 R'] += abs(bd - 2.1 * r) < 1e-12
for k, v in ok.items(): print('%3d / %d  %s' % (v, len(cases), k))
