#!/usr/bin/env python3
"""Compare two full-precision packings, in ulps.

Usage: packing_ulps.py REF_STDOUT TEST_STDOUT

Each file: lines `id x y z r` (as printed with %.17g by the probe described in
../tutorial_rerun.md); other lines are ignored.  Prints how many spheres are
bit-identical, the first differing id, and the distribution of the largest
per-sphere difference in ulps (of REF's value) and in absolute terms.
"""
import math
import sys


def load(path):
    d = {}
    for ln in open(path):
        t = ln.split()
        if len(t) == 5 and t[0].isdigit():
            d[int(t[0])] = [float(x) for x in t[1:]]
    return d


def main(argv):
    if len(argv) != 3:
        sys.stderr.write(__doc__)
        return 2
    a, b = load(argv[1]), load(argv[2])
    print('spheres: %d vs %d; same ids: %s' % (len(a), len(b), set(a) == set(b)))
    common = sorted(set(a) & set(b))
    same = [i for i in common if a[i] == b[i]]
    diff = [i for i in common if a[i] != b[i]]
    print('bit-identical: %d; differing: %d; first differing id: %s'
          % (len(same), len(diff), diff[0] if diff else None))
    ulps = sorted(max(abs(x - y) / math.ulp(x) if x != y else 0.0
                      for x, y in zip(a[i], b[i])) for i in diff)
    absd = sorted((max(abs(x - y) for x, y in zip(a[i], b[i])), i) for i in diff)
    if ulps:
        for q in (0.5, 0.9, 0.99, 1.0):
            print('  %3d%% of differing spheres within %.0f ulp'
                  % (q * 100, ulps[min(int(q * len(ulps)), len(ulps) - 1)]))
        for t in (1e-12, 1e-10, 1e-9):
            print('  spheres differing by more than %g: %d' % (t, sum(d > t for d, _ in absd)))
        d, i = absd[-1]
        print('  largest: %.3g at id %d: %s vs %s' % (d, i, a[i], b[i]))
    return 0


if __name__ == '__main__':
    sys.exit(main(sys.argv))
