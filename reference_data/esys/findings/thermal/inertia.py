# Inertia of RotThermalSphere vs RotSphere: same torque at step 1 (same initial state, RotFriction), so find forms
# aa = M op I such that one double M explains both runs. usage: python3 inertia.py
import math
def load(d):
    S = {}
    for line in open(d + "/state.txt"):
        f = line.split()
        if f[0] == "1": S[int(f[1])] = (float(f[23]), float(f[25]), [float(v) for v in f[19:22]])
    return S
R = load("p_RotSphere_RF"); T = load("p_RotThermalSphere_RF")
Iforms = {"0.4*m*r*r": lambda m, r: 0.4 * m * r * r, "0.4*m*(r*r)": lambda m, r: 0.4 * m * (r * r), "m*r*r*0.4": lambda m, r: m * r * r * 0.4,
          "0.5*m*r*r": lambda m, r: 0.5 * m * r * r, "0.5*m*(r*r)": lambda m, r: 0.5 * m * (r * r), "m*r*r*0.5": lambda m, r: m * r * r * 0.5,
          "2*m*r*r/5": lambda m, r: 2 * m * r * r / 5, "m*r*r/2": lambda m, r: m * r * r / 2}
ops = {"M/I": lambda M, I: M / I, "M*(1/I)": lambda M, I: M * (1.0 / I), "(1/I)*M": lambda M, I: (1.0 / I) * M}
for ir, fr in Iforms.items():
    if "0.4" not in ir and "/5" not in ir: continue
    for it, ft in Iforms.items():
        if "0.5" not in it and "/2" not in it: continue
        for on, op in ops.items():
            for on2, op2 in ops.items():
                ok = 0; n = 0
                for i in R:
                    m, r, aar = R[i]; _, _, aat = T[i]
                    for c in range(3):
                        n += 1
                        M0 = aar[c] * fr(m, r)
                        M = M0
                        for _ in range(4): M = math.nextafter(M, -math.inf)
                        found = False
                        for _ in range(9):
                            if op(M, fr(m, r)) == aar[c] and op2(M, ft(m, r)) == aat[c]: found = True; break
                            M = math.nextafter(M, math.inf)
                        ok += found
                if ok == n: print("consistent: RotSphere aa=%s with I=%s; RotThermalSphere aa=%s with I=%s (%d/%d)" % (on, ir, on2, it, ok, n))
