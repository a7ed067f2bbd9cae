"""Y line: mixed-disc quadratics (W from disc i, |P|^2 and P.V0 from disc j, S = R0 + r_k), 8 combos."""
import sys, math, itertools, collections
from t4 import sets, setup, dot, n2
st = collections.Counter()
for name, cs in sets.items():
    for p1,p2,r1,r2,ol in cs:
        n, V0, V1 = setup(p1,p2,r1,r2)
        Ps = {1:p1, 2:p2}; rs = {1:r1, 2:r2}
        for i,j,k in itertools.product((1,2),(1,2),(1,2)):
            Pi, Pj = Ps[i], Ps[j]
            R0 = dot(n,V0); R1 = dot(n,V1); S = R0 + rs[k]; W = [V0[0]-Pi[0], V0[1]-Pi[1]]
            qa = dot(V1,V1) - R1*R1; qb = 2*dot(W,V1) - 2*S*R1
            qc = (dot(V0,V0) + (n2(Pj) - 2*dot(Pj,V0))) - S*S
            d = qb*qb - 4*qa*qc
            if not d >= 0 or qa == 0: continue
            s = math.sqrt(d); best = None
            for z in ((-qb - s)/(2*qa), (-qb + s)/(2*qa)):
                r = R0 + R1*z
                if r > 0 and (best is None or r < best[1]): best = (z, r)
            if best and best[0] == ol[2]: st[(i,j,k,name)] += 1
for i,j,k in itertools.product((1,2),(1,2),(1,2)):
    print((i,j,k), [st[(i,j,k,nm)] for nm in sets], [len(sets[nm]) for nm in sets])
