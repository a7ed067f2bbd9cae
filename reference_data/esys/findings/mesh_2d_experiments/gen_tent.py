# generates s_tent.txt + tent.msh: a 4-triangle pyramid-ish mesh (non-coplanar, shared edges), random particles near it
import random
random.seed(3)
nodes = [(10, (0.0, 0.0, 0.0)), (11, (2.0, 0.0, 0.0)), (12, (2.0, 0.0, 2.0)), (13, (0.0, 0.0, 2.0)), (4, (1.05, 0.55, 0.95))]
faces = [(0, (10, 4, 11)), (1, (11, 4, 12)), (2, (12, 4, 13)), (3, (13, 4, 10))]
parts = []
while len(parts) < 60:
    R = random.uniform(0.2, 0.5)
    x = (random.uniform(-0.4, 2.4), random.uniform(-0.5, 1.0), random.uniform(-0.4, 2.4))
    parts.append(x + (R,))
with open("tent.msh", "w") as f:
    f.write("3D-Nodes %d\n" % len(nodes))
    for nid, p in nodes: f.write("%d %d %d %r %r %r\n" % (nid, nid, 0, p[0], p[1], p[2]))
    f.write("Tri3 %d\n" % len(faces))
    for fid, (a, b, c) in faces: f.write("%d %d %d %d %d\n" % (fid, 0, a, b, c))
print(repr({"nodes": nodes, "faces": faces, "K": 987.654, "parts": parts, "meshfile": "tent.msh"}))
