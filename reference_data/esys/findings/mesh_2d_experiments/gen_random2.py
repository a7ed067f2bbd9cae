# generates s_rand.txt: a random tilted triangle and particles near its face, edges and vertices
import random, math
import sys; random.seed(int(sys.argv[1])); ids = [int(v) for v in sys.argv[2].split(",")]; fo = [int(v) for v in sys.argv[3].split(",")]
def sub(a,b): return [a[i]-b[i] for i in range(3)]
def add(a,b): return [a[i]+b[i] for i in range(3)]
def mul(a,s): return [a[i]*s for i in range(3)]
def cross(a,b): return [a[1]*b[2]-a[2]*b[1], a[2]*b[0]-a[0]*b[2], a[0]*b[1]-a[1]*b[0]]
def norm(a): return math.sqrt(sum(c*c for c in a))
P = [[random.uniform(-3,3) for _ in range(3)] for _ in range(3)]
n = cross(sub(P[2],P[0]), sub(P[1],P[0])); n = mul(n, 1/norm(n))
parts = []
for k in range(20):   # face
    a, b = random.random(), random.random()
    if a + b > 1: a, b = 1-a, 1-b
    q = add(P[0], add(mul(sub(P[1],P[0]),a), mul(sub(P[2],P[0]),b)))
    R = random.uniform(0.1,0.4)
    q = add(q, mul(n, random.uniform(-0.9,0.95)*R))
    parts.append((q[0],q[1],q[2],R))
for k in range(20):   # edges: point on edge, pushed outward in plane and along n
    i = k % 3; A, B = P[i], P[(i+1)%3]; C = P[(i+2)%3]
    t = random.uniform(0.15,0.85)
    q = add(A, mul(sub(B,A),t))
    e = sub(B,A); out = cross(e, n); out = mul(out, 1/norm(out))
    if sum(out[j]*(C[j]-A[j]) for j in range(3)) > 0: out = mul(out,-1)
    R = random.uniform(0.1,0.4)
    q = add(q, add(mul(out, random.uniform(0.05,0.6)*R), mul(n, random.uniform(-0.6,0.6)*R)))
    parts.append((q[0],q[1],q[2],R))
for k in range(12):   # vertices
    i = k % 3; A = P[i]; cen = mul(add(P[0],add(P[1],P[2])),1/3.)
    out = sub(A,cen); out = mul(out,1/norm(out))
    R = random.uniform(0.1,0.4)
    q = add(A, add(mul(out, random.uniform(0.1,0.6)*R), mul(n, random.uniform(-0.6,0.6)*R)))
    parts.append((q[0],q[1],q[2],R))
Ks = 1234.567
P = [P[fo.index(j)] for j in range(3)]
print(repr({"nodes": [(ids[j], tuple(P[j])) for j in range(3)], "faces": [(0, tuple(ids[fo[j]] for j in range(3)))], "K": Ks, "parts": parts}))
