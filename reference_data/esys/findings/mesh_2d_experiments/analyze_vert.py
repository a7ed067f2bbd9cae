# vertex contacts of s_rand (ids 40..51): many candidate orderings, bit-exact counts
import ast, math, sys
exec(open("analyze_common.py").read())
res = {}
for i in range(40, 52):
    x = S["parts"][i][:3]; R = S["parts"][i][3]
    a = (i - 40) % 3; V = P[a]
    for name, f in cands_radial.items():
        D = sub(x, V)
        res.setdefault(name, []).append(f(D, R) == list(obs[i]))
for k, v in sorted(res.items(), key=lambda kv: -sum(kv[1])):
    print(sum(v), "/", len(v), k, "".join("1" if b else "." for b in v))
