"""Y line: which single intermediate of the global candidate, moved by k ulp, gives the library's x (= r)?
Run on cases where the candidate misses.  Prints, per intermediate, how many misses it can explain and k."""
import sys, math, random, collections, pickle; sys.path.insert(0,'../fillin')
from oracle import fillinwp2
def dot(a,b): return a[0]*b[0] + a[1]*b[1]
def n2(p): return p[0]*p[0] + p[1]*p[1]
def nud(x, k):
    for _ in range(abs(k)): x = math.nextafter(x, math.inf if k > 0 else -math.inf)
    return x
NAMES = ['e0','A0','A1','Y0','Y1','qa','qb','qc','d','s']
def run(p1, p2, r1, r2, pert=None):
    n = [1.0, 0.0]
    def P(name, v):
        return nud(v, pert[1]) if pert and pert[0] == name else v
    a = [p2[0]-p1[0], p2[1]-p1[1]]
    e0 = P('e0', 0.5*(((n2(p2) - n2(p1)) - r2*r2) + r1*r1)); e1 = r1 - r2
    A = [P('A0', a[0]-e1*n[0]), P('A1', a[1]-e1*n[1])]
    V0 = [0.0, P('Y0', e0/A[1])]; V1 = [1.0, P('Y1', -A[0]/A[1])]
    R0 = dot(n,V0); R1 = dot(n,V1); S = R0 + r2; W = [V0[0]-p2[0], V0[1]-p2[1]]
    qa = P('qa', dot(V1,V1) - R1*R1); qb = P('qb', 2*dot(W,V1) - 2*S*R1)
    qc = P('qc', (dot(V0,V0) + (n2(p2) - 2*dot(p2,V0))) - S*S)
    d = P('d', qb*qb - 4*qa*qc)
    if not d >= 0: return None
    s = P('s', math.sqrt(d))
    best = None
    for z in ((-qb - s)/(2*qa), (-qb + s)/(2*qa)):
        r = R0 + R1*z
        if r > 0 and (best is None or r < best[1]): best = (z, r)
    if best is None: return None
    z = best[0]; return z, V0[1] + V1[1]*z
random.seed(21)
def g(a,b): return round(random.uniform(a,b)*256)/256
expl = collections.Counter(); nm = 0; ks = collections.defaultdict(list)
for it in range(400):
    u1,u2 = g(-2,2), g(-2,2); r1,r2 = g(0.3,1.5), g(0.3,1.5); v1 = g(0.1,2.5); v2 = g(0.1,2.5)
    p1,p2 = [v1,u1],[v2,u2]
    for Dy in (1.0,-1.0):
        o = fillinwp2(p1+[0.0],p2+[0.0],[0.0,0.0,0.0],[0.0,Dy,0.0],r1,r2)
        if not o[0]: continue
        c = run(p1,p2,r1,r2)
        if c is None or c[0] == o[2]: continue
        nm += 1
        for name in NAMES:
            for k in list(range(-40,0)) + list(range(1,41)):
                cc = run(p1,p2,r1,r2,(name,k))
                if cc and cc[0] == o[2]:
                    expl[name] += 1; ks[name].append(k); break
print('misses', nm)
for name in NAMES: print(name, expl[name], sorted(collections.Counter(ks[name]).items()))
