# RotSphereVi getAngularVelocityT: which expression of w and aa reproduces it exactly? usage: python3 vi_wt.py RUNDIR
import sys
from collections import defaultdict
S = defaultdict(dict)
for line in open(sys.argv[1] + "/state.txt"):
    f = line.split(); t, i = int(f[0]), int(f[1])
    S[t][i] = dict(w=[float(v) for v in f[11:14]], aa=[float(v) for v in f[19:22]], wT=[float(v) for v in f[29].split(",")])
dt = 2.0e-6
forms = {"w_prev + 0.5*dt*aa": lambda wp, w, aa: wp + 0.5 * dt * aa, "w_prev + aa*(0.5*dt)": lambda wp, w, aa: wp + aa * (0.5 * dt),
         "w_prev + (dt*0.5)*aa": lambda wp, w, aa: wp + (dt * 0.5) * aa, "w - 0.5*dt*aa": lambda wp, w, aa: w - 0.5 * dt * aa,
         "0.5*(w_prev+w)": lambda wp, w, aa: 0.5 * (wp + w), "w_prev + 0.5*(dt*aa)": lambda wp, w, aa: wp + 0.5 * (dt * aa),
         "w_prev + aa*dt*0.5": lambda wp, w, aa: wp + aa * dt * 0.5}
for n, f in forms.items():
    ok = tot = 0
    for t in S:
        if t - 1 not in S: continue
        for i in S[t]:
            for c in range(3):
                tot += 1; ok += f(S[t - 1][i]["w"][c], S[t][i]["w"][c], S[t][i]["aa"][c]) == S[t][i]["wT"][c]
    print("%-24s %d/%d" % (n, ok, tot))
