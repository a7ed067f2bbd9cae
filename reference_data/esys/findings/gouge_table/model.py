# Model of GougeConfig's main neighbour table: check inserts' cell ranges and query results.
import json, math, sys
L = [json.loads(l) for l in open(sys.argv[1])]
MAIN = [o for o in L if o['ev'] == 'ctor'][0]['this']
ctor = [o for o in L if o['ev'] == 'ctor' and o['this'] == MAIN][0]
bb = ctor['bbox']; sp = ctor['sp']
lo = bb[:3]; hi = bb[3:]
MODE = sys.argv[2] if len(sys.argv) > 2 else 'floor'
n = [int(math.floor((hi[i] - lo[i]) / sp)) if MODE == 'floor' else int(math.ceil((hi[i] - lo[i]) / sp)) for i in range(3)]
print('bbox', bb, 'sp', sp, 'ncells', n)
def idx(x, i):
    k = int(math.floor((x - lo[i]) / sp))
    return min(max(k, 0), n[i] - 1)
def rng(c, r):
    return [idx(c[i] - r, i) for i in range(3)], [idx(c[i] + r, i) for i in range(3)]
cells = {}
ok_i = bad_i = ok_q = bad_q = 0
key = lambda p, r: (tuple(p), r)
for o in L:
    if o.get('this') != MAIN: continue
    if o['ev'] == 'iit':
        s = o['s']; a, b = rng(s['p'], s['r'])
        if a == o['lo'] and b == o['hi']: ok_i += 1
        else:
            bad_i += 1
            if bad_i < 5: print('iit miss', s, o['lo'], o['hi'], a, b)
        for x in range(a[0], b[0] + 1):
            for y in range(a[1], b[1] + 1):
                for z in range(a[2], b[2] + 1):
                    cells.setdefault((x, y, z), []).append(key(s['p'], s['r']))
    elif o['ev'] == 'unv':
        a, b = rng(o['P'], o['rad'])
        got = set()
        for x in range(a[0], b[0] + 1):
            for y in range(a[1], b[1] + 1):
                for z in range(a[2], b[2] + 1):
                    got.update(cells.get((x, y, z), []))
        want = set(key(p, r) for p, r in o['res'])
        if got == want: ok_q += 1
        else:
            bad_q += 1
            if bad_q < 5: print('unv miss', o['P'], o['rad'], len(got), len(want))
print('inserts ok', ok_i, 'bad', bad_i, '; queries ok', ok_q, 'bad', bad_q)
