# edge contacts of s_rand (ids 20..39, edge (k%3, k%3+1)): closest-point candidates, bit-exact counts
exec(open("analyze_common.py").read())
def rad(D, R):
    d = norm(D); return mul(div(D, d), K*R*(R-d))
def cps(x, A, B):
    e = sub(B, A); L = norm(e)
    u = div(e, L)
    yield "A+u*((x-A).u)", add(A, mul(u, dot(sub(x, A), u)))
    yield "A+e*((x-A).e/(e.e))", add(A, mul(e, dot(sub(x, A), e)/dot(e, e)))
    yield "A+e*((x-A).e/L^2)", add(A, mul(e, dot(sub(x, A), e)/(L*L)))
    yield "A+e*(((x-A).u)/L)", add(A, mul(e, dot(sub(x, A), u)/L))
    yield "A+u*((x-A).e/L)", add(A, mul(u, dot(sub(x, A), e)/L))
    yield "D=(x-A)-u*((x-A).u)", None
    u2 = mul(e, 1.0/L)
    yield "A+u2*((x-A).u2)", add(A, mul(u2, dot(sub(x, A), u2)))
res = {}
for i in range(20, 40):
    x = S["parts"][i][:3]; R = S["parts"][i][3]; k = (i - 20) % 3
    for rev in [0, 1]:
        A, B = P[k], P[(k+1) % 3]
        if rev: A, B = B, A
        for name, c in cps(x, A, B):
            if c is None:
                u = div(sub(B, A), norm(sub(B, A))); xa = sub(x, A); D = sub(xa, mul(u, dot(xa, u)))
            else:
                D = sub(x, c)
            F = rad(D, R)
            # vertex additions?
            extra = [rad(sub(x, V), R) for V in P if norm(sub(x, V)) < R]
            ok = F == obs[i] or any(add(F, e) == obs[i] or add(e, F) == obs[i] for e in extra)
            res.setdefault((name, rev), []).append(ok)
for k, v in sorted(res.items(), key=lambda kv: -sum(kv[1])):
    print(sum(v), "/", len(v), k, "".join("1" if b else "." for b in v))
