#!/usr/bin/env python3
"""Compare two output folders of the same deck number by number.

Usage: compare_outputs.py REF_DIR TEST_DIR [--columns] [--merge-workers] [--skip GLOB ...] [--json OUT.json]

REF_DIR is normally ESyS-Particle's run, TEST_DIR esys-rs's.  Every file name
present in both folders is compared (names present in only one are listed).
Each file is split into lines and blank-separated tokens; tokens that parse as
numbers are compared numerically, others must be equal.

Checkpoint worker files (first line a particle count N, then N particle rows
with the particle id in column 5, as ESyS's `*_t=STEP_K.txt` with K >= 1)
are compared particle by particle by id, since ESyS writes particles in its
storage order and esys-rs in id order; ids present in only one file are
counted.  Columns 1-3 of these rows are positions, reported separately.

With --merge-workers, REF's worker files of one checkpoint (X_t=N_1.txt,
X_t=N_2.txt, ... ESyS writes one per worker process) are joined into one
before being compared with TEST's X_t=N_1.txt (esys-rs writes one file).

In files named stdout*, ESyS's own start-up messages (CSubLatticeControler::
initMPI(), "slave started at ...", "constructing FieldMaster for ...") are
dropped before comparing.

Per file: identical / differs, the first differing number (line, column, both
values, absolute difference, and the difference in units of the last digit
printed in REF), the largest absolute and last-digit difference, and the
number of differing numbers.  For files with many rows (savers' series), the
first row at which the largest difference reaches 1e-12, 1e-9, 1e-6, 1e-3, 1
is also printed.  With --columns, per column: how many numbers differ, the
largest difference and the largest |REF| value (the column's scale; the
last-digit measure means little for values printed near zero).  Files whose name carries a step (`t=STEP`) are summarised in
step order at the end: the growth of the difference with time.
"""
import fnmatch
import json
import math
import os
import re
import sys

NUM_RE = re.compile(r'^[-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?$')
THRESHOLDS = (1e-12, 1e-9, 1e-6, 1e-3, 1.0)


def last_digit_unit(tok):
    """10**(exponent of the last printed digit) of a numeric token."""
    m = NUM_RE.match(tok)
    mant, exp = m.group(1), m.group(2)
    e = int(exp[1:]) if exp else 0
    frac = len(mant.split('.')[1]) if '.' in mant else 0
    return 10.0 ** (e - frac)


def is_num(tok):
    return NUM_RE.match(tok) is not None or tok in ('nan', '-nan', 'inf', '-inf')


# ESyS's own progress messages on stdout (master and workers), not deck output
ESYS_BANNER_RE = re.compile(r'^(CSubLatticeControler::initMPI\(\)|slave started at |'
                            r'constructing FieldMaster for )')


def read_lines(path):
    with open(path, errors='replace') as f:
        lines = f.read().splitlines()
    if os.path.basename(path).startswith('stdout'):
        lines = [ln for ln in lines if not ESYS_BANNER_RE.match(ln)]
    return [ln.split() for ln in lines]


def particle_block(lines):
    """If lines look like a checkpoint worker file, return (n, {id: row}, rest)."""
    if not lines or len(lines[0]) != 1 or not lines[0][0].isdigit():
        return None
    n = int(lines[0][0])
    if n < 1:
        return None
    rows = lines[1:1 + n]
    if len(rows) != n or any(len(r) < 5 for r in rows):
        return None
    try:
        by_id = {int(r[4]): r for r in rows}
    except ValueError:
        return None
    if len(by_id) != n:
        return None
    return n, by_id, lines[1 + n:]


class Diff:
    def __init__(self):
        self.n_num = 0
        self.n_diff = 0
        self.text_diffs = []
        self.first = None
        self.max_abs = 0.0
        self.max_units = 0.0
        self.max_pos = 0.0
        self.row_max = []          # (row label, max abs diff in that row)
        self.cols = {}             # column -> [n differing, max abs diff, max |ref|]
        self.pos_rows = []         # per particle: largest position difference

    def row(self, label, ra, rb, pos_cols=0):
        rmax = 0.0
        pmax = 0.0
        if len(ra) != len(rb):
            self.text_diffs.append((label, 'column count %d vs %d' % (len(ra), len(rb))))
        for c, (a, b) in enumerate(zip(ra, rb)):
            if is_num(a) and is_num(b):
                self.n_num += 1
                col = self.cols.setdefault(c + 1, [0, 0.0, 0.0])
                try:
                    col[2] = max(col[2], abs(float(a)))
                except ValueError:
                    pass
                if a == b:
                    continue
                fa, fb = float(a), float(b)
                if fa == fb:
                    continue
                d = abs(fa - fb) if not (math.isnan(fa) or math.isnan(fb)) else math.inf
                self.n_diff += 1
                col[0] += 1
                col[1] = max(col[1], d)
                u = d / last_digit_unit(a) if NUM_RE.match(a) else math.inf
                if self.first is None:
                    self.first = (label, c + 1, a, b, d, u)
                self.max_abs = max(self.max_abs, d)
                self.max_units = max(self.max_units, u)
                rmax = max(rmax, d)
                if c < pos_cols:
                    self.max_pos = max(self.max_pos, d)
                    pmax = max(pmax, d)
            elif a != b:
                self.text_diffs.append((label, '%r vs %r' % (a, b)))
        self.row_max.append((label, rmax))
        if pos_cols:
            self.pos_rows.append(pmax)

    def summary(self):
        out = {'columns': {c: v for c, v in sorted(self.cols.items()) if v[0]},
               'numbers': self.n_num, 'differing': self.n_diff,
               'max_abs': self.max_abs, 'max_last_digit_units': self.max_units,
               'text_diffs': len(self.text_diffs)}
        if self.first:
            lab, col, a, b, d, u = self.first
            out['first'] = {'row': lab, 'col': col, 'ref': a, 'test': b, 'abs': d,
                            'last_digit_units': u}
        if len(self.row_max) > 20:
            reach = {}
            for t in THRESHOLDS:
                for lab, m in self.row_max:
                    if m >= t:
                        reach['%g' % t] = lab
                        break
            out['first_row_reaching'] = reach
        return out


def merged_workers(d, name):
    """Lines of all worker files X_t=N_K.txt (K >= 1) of d, particle blocks joined."""
    m = re.match(r'^(.*_t=\d+_)1\.txt$', name)
    parts = []
    k = 1
    while m and os.path.isfile(os.path.join(d, '%s%d.txt' % (m.group(1), k))):
        parts.append(read_lines(os.path.join(d, '%s%d.txt' % (m.group(1), k))))
        k += 1
    blocks = [particle_block(p) for p in parts]
    if len(parts) < 2 or not all(blocks):
        return None, len(parts)
    rows = [r for _, by_id, _ in blocks for r in by_id.values()]
    tail = [ln for _, _, rest in blocks for ln in rest]
    return [[str(len(rows))]] + rows + tail, len(parts)


def compare_file(pa, pb, la=None):
    if la is None:
        la = read_lines(pa)
    lb = read_lines(pb)
    d = Diff()
    info = {}
    ba, bb = particle_block(la), particle_block(lb)
    if ba and bb:
        na, ida, resta = ba
        nb, idb, restb = bb
        common = sorted(set(ida) & set(idb))
        info['particles'] = [na, nb]
        info['ids_only_in_ref'] = len(set(ida) - set(idb))
        info['ids_only_in_test'] = len(set(idb) - set(ida))
        for pid in common:
            d.row('id %d' % pid, ida[pid], idb[pid], pos_cols=3)
        for i, (ra, rb) in enumerate(zip(resta, restb)):
            d.row('tail line %d' % (i + 1), ra, rb)
        if len(resta) != len(restb):
            d.text_diffs.append(('tail', 'line count %d vs %d' % (len(resta), len(restb))))
    else:
        for i, (ra, rb) in enumerate(zip(la, lb)):
            d.row('line %d' % (i + 1), ra, rb)
        if len(la) != len(lb):
            d.text_diffs.append(('file', 'line count %d vs %d' % (len(la), len(lb))))
    s = d.summary()
    s.update(info)
    s['max_pos'] = d.max_pos
    p = sorted(d.pos_rows)
    s['median_pos'] = p[len(p) // 2] if p else 0.0
    s['identical'] = (d.n_diff == 0 and not d.text_diffs)
    s['text_diff_examples'] = d.text_diffs[:3]
    return s


def step_of(name):
    m = re.search(r't=(\d+)', name)
    return int(m.group(1)) if m else None


def main(argv):
    args = argv[1:]
    skips = ['*.py', '*.pyc', 'esys-rs.status', 'stderr.txt']
    js = None
    show_cols = False
    merge = False
    pos = []
    i = 0
    while i < len(args):
        if args[i] == '--skip':
            skips.append(args[i + 1])
            i += 2
        elif args[i] == '--merge-workers':
            merge = True
            i += 1
        elif args[i] == '--columns':
            show_cols = True
            i += 1
        elif args[i] == '--json':
            js = args[i + 1]
            i += 2
        else:
            pos.append(args[i])
            i += 1
    if len(pos) != 2:
        sys.stderr.write(__doc__)
        return 2
    ref, test = pos

    def files(d):
        return {f for f in os.listdir(d) if os.path.isfile(os.path.join(d, f))
                and not any(fnmatch.fnmatch(f, s) for s in skips)}
    fa, fb = files(ref), files(test)
    only_a, only_b = sorted(fa - fb), sorted(fb - fa)
    both = sorted(fa & fb, key=lambda f: (re.sub(r't=\d+', 't=#', f), step_of(f) or 0, f))
    results = {}
    for f in both:
        la = None
        if merge:
            la, nparts = merged_workers(ref, f)
        results[f] = compare_file(os.path.join(ref, f), os.path.join(test, f), la)
        if la is not None:
            results[f]['merged_ref_workers'] = nparts
    if merge:
        # the other workers' files were merged into _1
        only_a = [f for f in only_a if not re.match(r'^.*_t=\d+_([2-9]|\d\d+)\.txt$', f)]
    print('files compared: %d; only in %s: %d %s; only in %s: %d %s' % (
        len(both), ref, len(only_a), only_a[:5], test, len(only_b), only_b[:5]))
    for f in both:
        s = results[f]
        if s['identical']:
            line = 'identical (%d numbers)' % s['numbers']
        else:
            line = '%d of %d numbers differ, max %.3g (%.3g last-digit units)' % (
                s['differing'], s['numbers'], s['max_abs'], s['max_last_digit_units'])
            if 'first' in s:
                fi = s['first']
                line += '; first at %s col %d: %s vs %s (%.3g, %.3g units)' % (
                    fi['row'], fi['col'], fi['ref'], fi['test'], fi['abs'],
                    fi['last_digit_units'])
            if s['text_diffs']:
                line += '; %d text diffs e.g. %s' % (s['text_diffs'], s['text_diff_examples'])
        if 'particles' in s:
            line += ' [particles %d vs %d, only-ref %d, only-test %d, max pos diff %.3g]' % (
                s['particles'][0], s['particles'][1], s['ids_only_in_ref'],
                s['ids_only_in_test'], s['max_pos'])
        if 'first_row_reaching' in s:
            line += ' [first row reaching: %s]' % s['first_row_reaching']
        print('%s: %s' % (f, line))
        if show_cols and s['columns']:
            print('   per column (col: n differing, max abs diff, max |ref|): ' + '; '.join(
                '%d: %d, %.3g, %.3g' % (c, v[0], v[1], v[2]) for c, v in s['columns'].items()))
    series = {}
    for f in both:
        if step_of(f) is not None:
            series.setdefault(re.sub(r't=\d+', 't=#', f), []).append((step_of(f), results[f]))
    for name, items in series.items():
        if len(items) < 2:
            continue
        print('growth, %s (step: differing numbers, max abs diff, max / median position diff, particles ref/test):'
              % name)
        for st, r in sorted(items, key=lambda x: x[0]):
            print('  %8d: %7d  %-10.3g %-10.3g %-10.3g %s' % (
                st, r['differing'], r['max_abs'], r['max_pos'], r['median_pos'],
                '%d/%d' % tuple(r['particles']) if 'particles' in r else ''))
    if js:
        with open(js, 'w') as f:
            json.dump({'only_ref': only_a, 'only_test': only_b, 'files': results}, f, indent=1)
    return 0


if __name__ == '__main__':
    sys.exit(main(sys.argv))
