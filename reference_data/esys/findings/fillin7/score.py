import pickle, sys
from cands import *
def score(cases, f, T=0.0):
    nr = nx = nb = 0
    for c in cases:
        u1, v1, u2, v2, r1, r2, X, R, o = c
        try: res = f(u1, v1, u2, v2, r1, r2)
        except ZeroDivisionError: res = None
        if res is None or not o[0]: continue
        nr += res[0] == o[3]; nx += res[1] + T == o[1]; nb += (res[0] == o[3] and res[1] + T == o[1])
    return nr, nx, nb
if __name__ == '__main__':
    cs = pickle.load(open(sys.argv[1], 'rb'))
    for nm, f in [('naive1', naive), ('naive2', lambda *a: naive(*a, ref=2)), ('twopar', twopar)]:
        print(nm, score(cs, f), len(cs))
