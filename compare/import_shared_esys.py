#!/usr/bin/env python3
"""Stores the ESyS-Particle 2.3.5 run of the CASE.md physics column made for the research dossier
(../shared/research/esys.md §7.4: 300000 steps, 3340 s, RotFriction, the shared settled packing)
as the cross-checker's reference for esys-particle/column_physics, with the cross-checker's metric
definitions (esys-rs src/crosscheck/mod.rs): 99 % front, max profile height per 2 mm bin, energies
from the floor top, T = t/sqrt(Hi/g) with Hi the highest particle top at t = 0 above the floor top.
A live ESyS run of this case takes about an hour on 2 cores.
usage: compare/import_shared_esys.py [SHARED_DIR]"""
import csv, json, math, os, sys

shared = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "..", "..", "shared")
ref = os.path.join(shared, "bench", "reference")
rows = list(csv.DictReader(open(os.path.join(ref, "esys_physics_energies.csv"))))
prof = list(csv.DictReader(open(os.path.join(ref, "esys_physics_profile.csv"))))
li, floor_top, g, rho = 0.02, 0.002, 9.81, 2650.0
hi = float(rows[0]["h_max"]) - floor_top
ts = math.sqrt(hi / g)
# the CSV's Ep is measured from z = 0: move it to the floor top with the column's mass (tag 2 of the .geo)
geo = open(os.path.join(os.path.dirname(__file__), "..", "esys_scripts", "column_collapse", "small_settled.geo")).read().split("BeginParticles")[1].split()
n = int(geo[1])
mass = sum(rho * 4.0 / 3.0 * math.pi * float(geo[2 + 6 * k + 3]) ** 3 for k in range(n) if geo[2 + 6 * k + 5] == "2")
ep_of = lambda r: float(r["Ep"]) - mass * g * floor_top
e0 = ep_of(rows[0]) + float(rows[0]["Ek_trans"]) + float(rows[0]["Ek_rot"])
series = {k: [] for k in ["Ep/E0", "Ek_trans/E0", "Ek_rot/E0", "E_diss/E0", "front (x-Li)/Li"]}
every = 10000
peak, eks = (0.0, 0.0), []
for r in rows:
    step = int(r["step"])
    if step % every:
        continue
    t = float(r["t"]) / ts
    ep, ekt, ekr = ep_of(r), float(r["Ek_trans"]), float(r["Ek_rot"])
    series["Ep/E0"].append([t, ep / e0])
    series["Ek_trans/E0"].append([t, ekt / e0])
    series["Ek_rot/E0"].append([t, ekr / e0])
    series["E_diss/E0"].append([t, (e0 - ep - ekt - ekr) / e0])
    series["front (x-Li)/Li"].append([t, (float(r["x_front99"]) - li) / li])
    if ekt + ekr > peak[1]:
        peak = (t, ekt + ekr)
    eks.append((t, ekt + ekr))
series["final profile h (m) vs x (m)"] = [[float(p["x_bin_center"]), float(p["h_surface_max_above_floor_top"])] for p in prof]
last = rows[-1]
rest = float("nan")
for t, e in reversed(eks):
    if e >= 0.01 * peak[1]:
        break
    rest = t
hf = max(float(p["h_surface_max_above_floor_top"]) for p in prof)
ep, ekt, ekr = ep_of(last), float(last["Ek_trans"]), float(last["Ek_rot"])
metrics = {
    "aspect_ratio": hi / li, "e0": e0, "ediss_fraction": (e0 - ep - ekt - ekr) / e0,
    "ek_peak_fraction": peak[1] / e0, "hf": hf, "hf_over_li": hf / li,
    "runout_normalised": (float(last["x_front99"]) - li) / li, "t_end": float(last["t"]) / ts,
    "t_peak_ek": peak[0], "t_rest": rest,
}
# JSON has no NaN: a quantity that is not defined (not at rest) is left out
metrics = {k: v for k, v in metrics.items() if v == v}
out = os.path.join(os.path.dirname(__file__), "..", "reference_data", "esys-particle", "column_physics")
os.makedirs(out, exist_ok=True)
summary = {"version": "2.3.5+dfsg2-6+b1", "command": "mpirun --oversubscribe -np 3 esysparticle column.py collapse small 300000 (research dossier, esys.md §7)",
           "wall_s": 3340.0, "particle_steps_per_s": 5058 * 300000 / 3340.0, "source": "stored", "metrics": metrics}
json.dump(summary, open(os.path.join(out, "metrics.json"), "w"), indent=2)
json.dump({"scalars": metrics, "series": series}, open(os.path.join(out, "series.json"), "w"))
open(os.path.join(out, "PROVENANCE.md"), "w").write(
    "# esys-particle, cross-checker case `column_physics`\n\n"
    "The ESyS-Particle 2.3.5 (Debian esys-particle 2.3.5+dfsg2-6+b1) run of the CASE.md physics column made for the\n"
    "research dossier (../shared/research/esys.md §7.4; outputs ../shared/bench/reference/esys_physics_energies.csv and\n"
    "esys_physics_profile.csv): RotFrictionPrms (ESyS has no rolling resistance), Kn = 6e3 N/m, Ks = 0.9 Kn, mu = 0.5774,\n"
    "back wall NRotElasticWallPrms, the shared settled packing, 2 workers, 300000 steps in 3340 s.\n"
    "Converted to the cross-checker's metrics by compare/import_shared_esys.py (regenerate: run it again).\n"
    "A live run of compare/cases/column_physics.toml in ESyS takes about an hour on 2 cores; `esys-rs compare ... --stored esys-particle` uses this file.\n")
print(json.dumps(metrics, indent=1))
