"""Shared pieces of the FillInWP probes: the ESyS oracle (../fillin/oracle.py, ctypes into
Debian's libGgGeometry) and the geometric model, the tangent sphere of three spheres and a plane
solved as N linear equations in (centre, r), whose solution line meets the first sphere's
quadric in two points. Run with Debian's /usr/bin/python3 (numpy)."""
import os, sys
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', 'fillin'))
import oracle  # noqa: E402
import numpy as np  # noqa: E402


def fits(ps, rs, q, n):
    """Both tangent spheres (centre, r) of spheres ps/rs and the plane (q, n), or []."""
    p1 = np.array(ps[0], float); r1 = rs[0]; rows = []; e = []; w = []
    for p, r in zip(ps[1:], rs[1:]):
        d = np.array(p) - p1; rows.append(d); e.append(0.5 * (d @ d - r * r + r1 * r1)); w.append(-(r - r1))
    n = np.array(n, float); rows.append(n); e.append(n @ (np.array(q) - p1)); w.append(1.0)
    B = np.column_stack([np.array(rows), -np.array(w)])
    k = np.linalg.svd(B)[2][-1]
    z0 = np.linalg.lstsq(B, np.array(e), rcond=None)[0]
    N = len(p1); y0, ky = z0[:N], k[:N]; s0 = z0[N] + r1; kr = k[N]
    qa = ky @ ky - kr * kr; qh = y0 @ ky - s0 * kr; qc = y0 @ y0 - s0 * s0
    disc = qh * qh - qa * qc
    if disc < 0 or abs(qa) < 1e-14:
        return []
    return [(p1 + y0 + t * ky, z0[N] + t * kr) for t in ((-qh - np.sqrt(disc)) / qa, (-qh + np.sqrt(disc)) / qa)]


def geo_ok(ps, rs, q, n):
    return any(r > 0 for _, r in fits(ps, rs, q, n))
