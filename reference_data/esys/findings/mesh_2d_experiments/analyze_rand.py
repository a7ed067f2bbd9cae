# compares ESyS one-step forces (s_rand.out) with candidate formulas, bit for bit
import ast, math, sys, itertools
S = ast.literal_eval(open(sys.argv[1]).read())
obs = {}
for line in open(sys.argv[2]):
    if line.startswith("t "):
        w = line.split(" v ")[1].split(" x ")[0]
        obs[int(line.split()[3])] = ast.literal_eval(w)
P = [list(n[1]) for n in S["nodes"]]; K = S["K"]
def sub(a,b): return [a[0]-b[0], a[1]-b[1], a[2]-b[2]]
def add(a,b): return [a[0]+b[0], a[1]+b[1], a[2]+b[2]]
def mul(a,s): return [a[0]*s, a[1]*s, a[2]*s]
def div(a,s): return [a[0]/s, a[1]/s, a[2]/s]
def dot(a,b): return a[0]*b[0]+a[1]*b[1]+a[2]*b[2]
def cross(a,b): return [a[1]*b[2]-a[2]*b[1], a[2]*b[0]-a[0]*b[2], a[0]*b[1]-a[1]*b[0]]
def norm(a): return math.sqrt(dot(a,a))
variants = {}
def normals():
    s1, s2 = sub(P[1],P[0]), sub(P[2],P[0])
    c = cross(s2, s1)
    yield "c21/norm", div(c, norm(c))
    yield "c21*(1/norm)", mul(c, 1.0/norm(c))
    c = mul(cross(s1, s2), -1.0)
    yield "-c12/norm", div(c, norm(c))
    c = cross(s1, s2)
    yield "c12/-norm", div(c, -norm(c))
    yield "c12*(-1/norm)", mul(c, -1.0/norm(c))
def forces_face(x, R, n):
    d = dot(sub(x, P[0]), n)
    yield "n*(K*R*(R-d))", mul(n, K*R*(R-d))
    yield "n*(K*(R-d)*R)", mul(n, K*(R-d)*R)
    yield "n*((R-d)*K*R)", mul(n, (R-d)*K*R)
    yield "n*(K*R)*(R-d)", mul(mul(n, K*R), R-d)
    yield "n*(R-d)*(K*R)", mul(mul(n, R-d), K*R)
    yield "n*(R-d)*K*R", mul(mul(mul(n, R-d), K), R)
    yield "(n*K*R*(R-d))", mul(mul(mul(n, K), R), R-d)
    yield "n*(K*R*(R-d)) d via x.n-P0.n", mul(n, K*R*(R-(dot(x,n)-dot(P[0],n))))
face_ids = range(0, 20)
res = {}
for (nn, n) in normals():
    for i in face_ids:
        x = list(S["parts"][i][:3]); R = S["parts"][i][3]
        for fn, F in forces_face(x, R, n):
            res.setdefault(nn + " | " + fn, []).append(F == list(obs[i]))
for k, v in sorted(res.items(), key=lambda kv: -sum(kv[1])):
    print(sum(v), "/", len(v), k)

print("---- vertices / edges")
def radial(D, R, how):
    dist = norm(D)
    if how == 0: return mul(D, K*R*(R-dist)/dist)
    if how == 1: return mul(div(D, dist), K*R*(R-dist))
    if how == 2: return mul(mul(D, 1.0/dist), K*R*(R-dist))
    if how == 3: return div(mul(D, K*R*(R-dist)), dist)
    if how == 4: return mul(D, (K*R*(R-dist))/dist)
    if how == 5: return mul(D, K*R*(R/dist-1.0))
def closest(x, A, B, how):
    e = sub(B, A)
    if how == "unit":
        u = div(e, norm(e)); t = dot(sub(x, A), u); return add(A, mul(u, t)), 0 <= t <= norm(e)
    if how == "unit*":
        u = mul(e, 1.0/norm(e)); t = dot(sub(x, A), u); return add(A, mul(u, t)), 0 <= t <= norm(e)
    if how == "param":
        s = dot(sub(x, A), e)/dot(e, e); return add(A, mul(e, s)), 0 <= s <= 1
    if how == "param2":
        s = dot(sub(x, A), e)/(norm(e)*norm(e)); return add(A, mul(e, s)), 0 <= s <= 1
res = {}
for i in range(20, len(S["parts"])):
    x = list(S["parts"][i][:3]); R = S["parts"][i][3]
    for how in range(6):
        for ch in ["unit", "unit*", "param", "param2"]:
            for rev in [0, 1]:
                tot = [0.0, 0.0, 0.0]; parts = []
                for a in range(3):
                    A, B = P[a], P[(a+1) % 3]
                    if rev: A, B = B, A
                    c, inside = closest(x, A, B, ch)
                    D = sub(x, c)
                    if inside and norm(D) < R: parts.append(radial(D, R, how))
                for a in range(3):
                    D = sub(x, P[a])
                    if norm(D) < R: parts.append(radial(D, R, how))
                for order in set(itertools.permutations(range(len(parts)))):
                    tot = [0.0, 0.0, 0.0]
                    for j in order: tot = add(tot, parts[j])
                    if tot == list(obs[i]): break
                res.setdefault((how, ch, rev), []).append((tot == list(obs[i]), len(parts)))
for k, v in sorted(res.items(), key=lambda kv: -sum(a for a, b in kv[1])):
    print(sum(a for a, b in v), "/", len(v), k, "n contacts:", [b for a, b in v])
