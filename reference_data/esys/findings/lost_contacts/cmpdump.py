import sys
def load(f):
    L = open(f).read().split('\n')
    n = int(L[2]); rows = {}
    for l in L[3:3+n]:
        w = l.split(); rows[int(w[4])] = w
    return rows
for t in range(18700, 20001, 100):
    a = load(f'esys/dump_t={t}_1.txt'); b = load(f'rs/dump_t={t}_1.txt')
    only_a = sorted(set(a) - set(b)); only_b = sorted(set(b) - set(a))
    d = [k for k in a if k in b and a[k] != b[k]]
    print(t, len(a), len(b), 'only esys', only_a, 'only rs', only_b, 'differ', len(d), sorted(d)[:8])
