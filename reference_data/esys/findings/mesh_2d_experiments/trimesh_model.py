# Candidate model of ESyS's NRotElasticTriMesh force (one particle, whole mesh), used by the analyzers.
import math, itertools
def sub(a,b): return [a[0]-b[0], a[1]-b[1], a[2]-b[2]]
def add(a,b): return [a[0]+b[0], a[1]+b[1], a[2]+b[2]]
def mul(a,s): return [a[0]*s, a[1]*s, a[2]*s]
def div(a,s): return [a[0]/s, a[1]/s, a[2]/s]
def dot(a,b): return a[0]*b[0]+a[1]*b[1]+a[2]*b[2]
def cross(a,b): return [a[1]*b[2]-a[2]*b[1], a[2]*b[0]-a[0]*b[2], a[0]*b[1]-a[1]*b[0]]
def norm(a): return math.sqrt(dot(a,a))
def face_normal(A, B, C):
    c = cross(sub(C, A), sub(B, A)); return div(c, norm(c))
def face_inside(x, A, B, C):
    # barycentric-style test on the projection (inclusive)
    n = face_normal(A, B, C)
    for (P, Q) in [(A, B), (B, C), (C, A)]:
        if dot(cross(sub(Q, P), sub(x, P)), n) > 0: return False   # sign chosen so that inside => <= 0 for CW front
    return True
def contacts(x, R, K, nodes, faces, edge_rule="local"):
    """nodes: {id: [x,y,z]}, faces: [(fid, (a,b,c))]; returns dict kind -> list of forces (in mesh order)"""
    out = {"face": [], "edge": [], "vertex": []}
    edges = []
    for fid, (a, b, c) in faces:
        A, B, C = nodes[a], nodes[b], nodes[c]
        n = face_normal(A, B, C); d = dot(sub(x, A), n)
        ins = face_inside(x, A, B, C)
        if ins and abs(d) < R: out["face"].append(mul(n, K*R*(R-d)))
        loc = [(a, b), (b, c), (a, c)] if edge_rule == "local" else [(a, b), (b, c), (c, a)]
        for e in loc:
            if edge_rule == "idasc": e = tuple(sorted(e))
            key = tuple(sorted(e))
            if key not in [tuple(sorted(q[0])) for q in edges]: edges.append((e, [fid]))
            else:
                for q in edges:
                    if tuple(sorted(q[0])) == key: q[1].append(fid)
    fmap = dict(faces)
    for (a, b), fids in edges:
        A, B = nodes[a], nodes[b]
        u = div(sub(B, A), norm(sub(B, A))); xa = sub(x, A); t = dot(xa, u)
        D = sub(xa, mul(u, t)); dist = norm(D)
        if 0 <= t <= norm(sub(B, A)) and dist < R:
            if any(face_inside(x, *[nodes[v] for v in fmap[f]]) for f in fids): continue
            out["edge"].append(mul(div(D, dist), K*R*(R-dist)))
    for vid in sorted(nodes):
        D = sub(x, nodes[vid]); dist = norm(D)
        if dist < R: out["vertex"].append(mul(div(D, dist), K*R*(R-dist)))
    return out
def total(parts, order=("face", "edge", "vertex")):
    t = [0.0, 0.0, 0.0]
    for k in order:
        for f in parts[k]: t = add(t, f)
    return t
def matches(obs, parts):
    """which summation orders of the three kinds reproduce obs bit for bit"""
    return [o for o in itertools.permutations(("face", "edge", "vertex")) if total(parts, o) == list(obs)]
