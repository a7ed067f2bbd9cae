"""Y line, param x: enumerate quadratic coefficient / root forms; score r (= x) bits on yex 'p', 'n', random."""
import sys, pickle, collections, math, itertools
def dot(a,b): return a[0]*b[0] + a[1]*b[1]
def n2(p): return p[0]*p[0] + p[1]*p[1]
yex = pickle.load(open('/tmp/f8/yex.pkl','rb'))
yc = pickle.load(open('/tmp/f8/ycases.pkl','rb'))
sets = {}
for k in ('p','n'):
    sets[k] = [([v1,u1],[v2,u2],r1,r2,ol) for (u1,v1,u2,v2,r1,r2,X,R,o),ol in yex[k] if ol[0]][:300]
sets['rand'] = yc
def setup(p1,p2,r1,r2,D=(0.0,1.0)):
    L = math.sqrt(n2(D)); n = [-D[1]/L, D[0]/L]
    if dot(n,p1) < 0: n = [-n[0],-n[1]]
    a = [p2[0]-p1[0], p2[1]-p1[1]]
    e0 = 0.5*(((n2(p2) - n2(p1)) - r2*r2) + r1*r1); e1 = r1 - r2
    A = [a[0]-e1*n[0], a[1]-e1*n[1]]
    V0 = [0.0, e0/A[1]]; V1 = [1.0, -A[0]/A[1]]
    return n, V0, V1
def quad(n, V0, V1, P, rq, bf, cf):
    R0 = dot(n,V0); R1 = dot(n,V1); S = R0 + rq; W = [V0[0]-P[0], V0[1]-P[1]]
    qa = dot(V1,V1) - R1*R1
    if bf == 0: qb = 2*dot(W,V1) - 2*S*R1
    elif bf == 1: qb = 2*(dot(W,V1) - S*R1)
    elif bf == 2: qb = 2*dot(W,V1) - 2*(S*R1)
    elif bf == 3: qb = (2*dot(V0,V1) - 2*dot(P,V1)) - 2*S*R1
    elif bf == 4: qb = 2*(dot(V0,V1) - dot(P,V1)) - 2*S*R1
    elif bf == 5: qb = 2*((dot(V0,V1) - dot(P,V1)) - S*R1)
    if cf == 0: qc = (dot(V0,V0) + (n2(P) - 2*dot(P,V0))) - S*S
    elif cf == 1: qc = dot(W,W) - S*S
    elif cf == 2: qc = ((dot(V0,V0) - 2*dot(P,V0)) + n2(P)) - S*S
    elif cf == 3: qc = dot(V0,V0) + ((n2(P) - 2*dot(P,V0)) - S*S)
    elif cf == 4: qc = (dot(V0,V0) - 2*dot(P,V0)) + (n2(P) - S*S)
    elif cf == 5: qc = dot(V0,V0) + (n2(P) - 2*dot(P,V0) - S*S)
    return qa, qb, qc, R0, R1
def roots(qa,qb,qc,rf):
    if qa == 0: return [-qc/qb] if qb != 0 else []
    if rf == 0:
        d = qb*qb - 4*qa*qc
        if not d >= 0: return []
        s = math.sqrt(d); return [(-qb - s)/(2*qa), (-qb + s)/(2*qa)]
    if rf == 1:
        b = qb/2; d = b*b - qa*qc
        if not d >= 0: return []
        s = math.sqrt(d); return [(-b - s)/qa, (-b + s)/qa]
    if rf == 2:
        d = qb*qb - 4*qa*qc
        if not d >= 0: return []
        s = math.sqrt(d); return [-(qb + s)/(2*qa), -(qb - s)/(2*qa)]
    if rf == 3:
        d = qb*qb - (4*qa)*qc
        if not d >= 0: return []
        s = math.sqrt(d); return [(-qb - s)/(2*qa), (-qb + s)/(2*qa)]
def main():
    res = collections.Counter()
    for name, cs in sets.items():
        for p1,p2,r1,r2,ol in cs:
            n, V0, V1 = setup(p1,p2,r1,r2)
            for qd, bf, cf, rf in itertools.product((1,2), range(6), range(6), range(4)):
                P, rq = (p2, r2) if qd == 2 else (p1, r1)
                qa,qb,qc,R0,R1 = quad(n,V0,V1,P,rq,bf,cf)
                best = None
                for z in roots(qa,qb,qc,rf):
                    r = R0 + R1*z
                    if r > 0 and (best is None or r < best[1]): best = (z, r)
                if best and best[0] == ol[2]: res[(qd,bf,cf,rf,name)] += 1
    tot = collections.Counter()
    for (qd,bf,cf,rf,name),v in res.items(): tot[(qd,bf,cf,rf)] += v
    for k,v in tot.most_common(12): print(k, v, [res[k+(nm,)] for nm in sets], [len(sets[nm]) for nm in sets])
if __name__ == "__main__": main()
