# Like vw_check.py but tries several floating-point forms of the same normal law and of a = F/m.
import sys, math, itertools
K = float(sys.argv[2]); st = {}
for line in open(sys.argv[1]):
    w = line.split()
    t, i = int(w[0]), int(w[1])
    st[(t, i)] = dict(x=[float(c) for c in w[3:6]], a=[float(c) for c in w[15:18]], m=float(w[23]), r=float(w[25]))
ts = sorted({t for t, _ in st}); ids = sorted({i for _, i in st})
forms = {
  "D*(k*(dist-r0)/dist)": lambda D, dist, r0, k: [D[c] * (k * (dist - r0) / dist) for c in range(3)],
  "(D/dist)*(k*(dist-r0))": lambda D, dist, r0, k: [(D[c] / dist) * (k * (dist - r0)) for c in range(3)],
  "D*(1/dist)*(k*(dist-r0))": lambda D, dist, r0, k: [(D[c] * (1.0 / dist)) * (k * (dist - r0)) for c in range(3)],
  "D*((dist-r0)*k/dist)": lambda D, dist, r0, k: [D[c] * ((dist - r0) * k / dist) for c in range(3)],
  "D*(k*((dist-r0)/dist))": lambda D, dist, r0, k: [D[c] * (k * ((dist - r0) / dist)) for c in range(3)],
  "-(D/dist)*(k*(r0-dist))": lambda D, dist, r0, k: [-(D[c] / dist) * (k * (r0 - dist)) for c in range(3)],
  "(D*k)*((dist-r0)/dist)": lambda D, dist, r0, k: [(D[c] * k) * ((dist - r0) / dist) for c in range(3)],
}
accs = {"F/m": lambda f, m: f / m, "F*(1/m)": lambda f, m: f * (1.0 / m)}
kf = {"K*(0.5*r0)": lambda r0: K * (0.5 * r0), "0.5*(K*r0)": lambda r0: 0.5 * (K * r0)}
for (fn, form), (an, acc), (kn, kk) in itertools.product(forms.items(), accs.items(), kf.items()):
    nbad = nexact = 0; maxrel = 0.0
    for t in ts[1:]:
        F = {i: [0.0, 0.0, 0.0] for i in ids}
        for i in ids:
            for j in ids:
                if j <= i: continue
                x1, x2 = st[(t - 1, i)]["x"], st[(t - 1, j)]["x"]
                r0 = st[(t, i)]["r"] + st[(t, j)]["r"]
                D = [x1[c] - x2[c] for c in range(3)]
                d2 = D[0] * D[0] + D[1] * D[1] + D[2] * D[2]
                if d2 >= r0 * r0: continue
                f = form(D, math.sqrt(d2), r0, kk(r0))
                for c in range(3):
                    F[j][c] += f[c]; F[i][c] -= f[c]
        for i in ids:
            m = st[(t, i)]["m"]
            for c in range(3):
                a = st[(t, i)]["a"][c]; e = acc(F[i][c], m)
                if a == e: nexact += 1
                else:
                    nbad += 1
                    if a != 0: maxrel = max(maxrel, abs(e - a) / abs(a))
    print("%-28s %-8s %-12s exact %5d differ %5d maxrel %.3g" % (fn, an, kn, nexact, nbad, maxrel))
