# usage: analyze_model.py SPEC OUT [edge_rule]: compares every particle's one-step force with trimesh_model
import ast, sys
from trimesh_model import *
S = ast.literal_eval(open(sys.argv[1]).read())
rule = sys.argv[3] if len(sys.argv) > 3 else "local"
obs = {}
for line in open(sys.argv[2]):
    if line.startswith("t 1 "):
        obs[int(line.split()[3])] = list(ast.literal_eval(line.split(" v ")[1].split(" x ")[0]))
nodes = {n[0]: list(n[1]) for n in S["nodes"]}
faces = [(f[0], tuple(f[1])) for f in S["faces"]]
nok = 0; kinds = {}
for i, p in enumerate(S["parts"]):
    parts = contacts(list(p[:3]), p[3], S["K"], nodes, faces, rule)
    m = matches(obs[i], parts)
    sig = tuple(len(parts[k]) for k in ("face", "edge", "vertex"))
    kinds.setdefault(sig, [0, 0]); kinds[sig][1] += 1
    if m: nok += 1; kinds[sig][0] += 1
    elif len(sys.argv) > 4: print("MISMATCH", i, sig, obs[i], total(parts))
print(rule, "bit-exact:", nok, "/", len(S["parts"]), "by (faces, edges, vertices) touched:", kinds)
