#!/usr/bin/env python3
"""Extract the code listings of Appendix A of ESyS-Particle's tutorial PDF.

Usage: extract_tutorial.py TUTORIAL.pdf[.gz] OUTDIR [NAME ...]

Writes every listing of Appendix A ("Code-listings for tutorial examples":
bingle.py ... shearcell.py, floorMesh.msh, the GenGeo examples) to OUTDIR,
one file per listing, named after its section heading (the heading prints
underscores as blanks: "A.1.9 slope fail.py" -> slope_fail.py).  With NAMEs,
only those files are written.  Prints one line per file written.

How: the listings are set in a monospaced font (CMTT), so the text is rebuilt
from word boxes (`pdftotext -bbox-layout`, poppler) rather than from
`pdftotext -layout`, whose column placement drifts by a blank or two from line
to line (fatal for Python indentation).  For each word the column is
round((xMin - left margin) / character width); the left margin is the xMin of
the running page header ("APPENDIX A. ..."), the character width is the
median width per character over the page's words.  Blank lines inside a page
come from the vertical gap (in units of the median line pitch).  The page
header line, the page number and any blank lines at a page break are dropped
(they cannot be recovered; Python does not need them).  Output is
deterministic for a given PDF and poppler version.  The script holds no text
of the listings; it needs only `pdftotext` on PATH.
"""
import gzip
import html
import os
import re
import statistics
import subprocess
import sys
import tempfile

WORD_RE = re.compile(
    r'<word xMin="([-\d.]+)" yMin="([-\d.]+)" xMax="([-\d.]+)" yMax="([-\d.]+)">(.*?)</word>')
HEADING_RE = re.compile(r'^A\.\d+(\.\d+)?$')


def bbox_pages(pdf_path):
    """Return a list of pages, each a list of (x0, y0, x1, y1, text) words."""
    with tempfile.TemporaryDirectory() as tmp:
        if pdf_path.endswith('.gz'):
            plain = os.path.join(tmp, 'tutorial.pdf')
            with gzip.open(pdf_path, 'rb') as src, open(plain, 'wb') as dst:
                dst.write(src.read())
            pdf_path = plain
        out = subprocess.run(['pdftotext', '-bbox-layout', pdf_path, '-'],
                             check=True, capture_output=True).stdout.decode('utf-8')
    pages = []
    for chunk in out.split('<page ')[1:]:
        words = [(float(a), float(b), float(c), float(d), html.unescape(t))
                 for a, b, c, d, t in WORD_RE.findall(chunk)]
        pages.append(words)
    return pages


def group_lines(words):
    """Group words into lines by their top edge; sorted top to bottom, left to right."""
    lines = {}
    for w in words:
        key = round(w[1] * 2) / 2
        # merge with an existing line within 3 pt (headings mix fonts)
        for k in lines:
            if abs(k - key) <= 3.0:
                key = k
                break
        lines.setdefault(key, []).append(w)
    return [sorted(ws) for _, ws in sorted(lines.items())]


def appendix_a_pages(pages):
    """Yield (margin, body lines) for the pages whose running header is 'APPENDIX A. ...'."""
    for words in pages:
        lines = group_lines(words)
        if not lines:
            continue
        header = lines[0]
        if len(header) >= 2 and header[0][4] == 'APPENDIX' and header[1][4] == 'A.':
            yield header[0][0], lines[1:]


def extract(pdf_path):
    """Return a dict name -> listing text, in the order of the appendix."""
    pages = list(appendix_a_pages(bbox_pages(pdf_path)))
    # The listings' font metrics, over the whole appendix (most words are code):
    # word-box height and width per character of the monospaced font.
    body_words = [w for _, lines in pages for ln in lines for w in ln]
    code_h = statistics.median(w[3] - w[1] for w in body_words)
    code_words = [w for w in body_words if abs((w[3] - w[1]) - code_h) < 0.3]
    cw = statistics.median((w[2] - w[0]) / len(w[4]) for w in code_words)
    listings = {}
    current = None
    for margin, lines in pages:
        rows = []
        for ln in lines:
            first = ln[0]
            if HEADING_RE.match(first[4]) and (first[3] - first[1]) > code_h + 0.5:
                rows.append(('heading', first[1], '_'.join(w[4] for w in ln[1:])))
                continue
            text = ''
            for w in ln:
                col = int(round((w[0] - margin) / cw))
                if col < len(text):      # cannot happen in a monospaced listing
                    raise ValueError('overlapping words on line %r' % [x[4] for x in ln])
                text += ' ' * (col - len(text)) + w[4]
            rows.append(('code', first[1], text.rstrip()))
        code_ys = [y for k, y, _ in rows if k == 'code']
        gaps = [b - a for a, b in zip(code_ys, code_ys[1:]) if b > a]
        pitch = statistics.median(gaps) if gaps else None
        prev_y = None
        for kind, y, content in rows:
            if kind == 'heading':
                # a listing's heading names a file; others ("A.2 GenGeo examples") end one
                current = content if re.search(r'\.(py|msh)$', content) else None
                if current is not None:
                    listings[current] = []
                prev_y = None
                continue
            if current is None:
                continue
            if prev_y is not None and pitch:
                blanks = int(round((y - prev_y) / pitch)) - 1
                listings[current].extend([''] * max(blanks, 0))
            listings[current].append(content)
            prev_y = y
    return {k: '\n'.join(v).rstrip('\n') + '\n' for k, v in listings.items()}


def main(argv):
    if len(argv) < 3:
        sys.stderr.write(__doc__)
        return 2
    pdf, outdir, wanted = argv[1], argv[2], set(argv[3:])
    listings = extract(pdf)
    missing = wanted - set(listings)
    if missing:
        sys.stderr.write('not found in the PDF: %s\n' % ', '.join(sorted(missing)))
        return 1
    os.makedirs(outdir, exist_ok=True)
    for name, text in listings.items():
        if wanted and name not in wanted:
            continue
        with open(os.path.join(outdir, name), 'w') as f:
            f.write(text)
        print('%s %d lines' % (name, text.count('\n')))
    return 0


if __name__ == '__main__':
    sys.exit(main(sys.argv))
