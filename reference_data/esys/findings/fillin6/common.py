# shared helpers for fillin6 probes (Sphere3D::FillInWP black box)
import sys, math, random
sys.path.insert(0, '/work/main/reference_data/esys/findings/fillin')
import oracle

def q(x, bits):
    """round x to a multiple of 2^-bits"""
    return round(x * 2**bits) / 2**bits

def case_z(rng, bits=None, Q=(0.0, 0.0, 0.0)):
    """packing-like: target sphere resting on the plane z=Q.z, three spheres touching it, clear of the plane"""
    while True:
        r = rng.uniform(0.1, 0.5)
        M = [Q[0] + rng.uniform(-1, 1), Q[1] + rng.uniform(-1, 1), Q[2] + r]
        ps = []; rs = []
        for j in range(3):
            while True:
                rj = rng.uniform(0.1, 0.5)
                d = [rng.gauss(0, 1) for _ in range(3)]
                L = math.sqrt(sum(x * x for x in d))
                p = [M[i] + (r + rj) * d[i] / L for i in range(3)]
                if p[2] - Q[2] > rj * 1.05:
                    break
            ps.append(p); rs.append(rj)
        if bits is not None:
            ps = [[q(x, bits) for x in p] for p in ps]; rs = [q(x, bits) for x in rs]
            if min(rs) <= 0: continue
        return ps, rs

def call(ps, rs, Q, N):
    return oracle.fillinwp3(ps[0], ps[1], ps[2], Q, N, rs[0], rs[1], rs[2])

def perm_case(ps, rs, Q, N, perm):
    """permute axes: new axis i = old axis perm[i]"""
    f = lambda v: [v[perm[i]] for i in range(3)]
    return [f(p) for p in ps], rs, f(Q), f(N)
