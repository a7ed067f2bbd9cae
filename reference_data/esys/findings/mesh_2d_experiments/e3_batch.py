# e3: one-step force probe for many non-interacting particles against one mesh (no pair groups):
# m=1, dt=1, v0=0 => v(1) = F(x0) exactly (v += F*(1/m)*dt).
# usage: e3_batch.py SPECFILE   (SPECFILE: python literal dict with keys
#   parts=[(x,y,z,r),...], nodes=[(id,(x,y,z)[,tag]),...], faces=[(id,(n0,n1,n2)[,tag]),...], K, gs, law, extra)
import sys, ast
from esys.lsm import *
from esys.lsm.util import *
S = ast.literal_eval(open(sys.argv[1]).read())
sim = LsmMpi(numWorkerProcesses=1, mpiDimList=[1, 1, 1])
sim.initNeighbourSearch(particleType=S.get("ptype", "NRotSphere"), gridSpacing=S.get("gs", 2.5), verletDist=S.get("skin", 0.1))
sim.setSpatialDomain(BoundingBox(Vec3(-10, -10, -10), Vec3(10, 10, 10)))
if S.get("twod"):
    sim.force2dComputations(True)
sim.setTimeStepSize(S.get("dt", 1.0))
sim.setNumTimeSteps(S.get("steps", 1))
for i, (x, y, z, r) in enumerate(S["parts"]):
    P = RotSphere if S.get("ptype") == "RotSphere" else NRotSphere
    p = P(id=i, posn=Vec3(x, y, z), radius=r, mass=S.get("mass", 1.0))
    p.setTag(S.get("ptag", [0] * len(S["parts"]))[i] if "ptag" in S else 0)
    sim.createParticle(p)
if "density" in S:
    sim.setParticleDensity(tag=0, mask=-1, Density=S["density"])
nodes = [(n[0], Vec3(*n[1])) + tuple(n[2:]) for n in S["nodes"]]
faces = [tuple(f) for f in S["faces"]]
try:
    if "meshfile" in S:
        sim.readMesh(S["meshfile"], "m", S.get("mtag", 0))
    else:
        sim.createTriMesh("m", nodes, faces)
    law = S.get("law", "elastic")
    if law == "elastic":
        sim.createInteractionGroup(NRotElasticTriMeshPrms(name="fw", meshName="m", normalK=S["K"]))
    elif law == "btag":
        sim.createInteractionGroup(NRotBondedTriMeshPrms(name="fw", meshName="m", normalK=S["K"], breakDistance=S["brk"], buildPrms=MeshTagBuildPrms(S["btag"], S["bmask"])))
    elif law == "bgap":
        sim.createInteractionGroup(NRotBondedTriMeshPrms(name="fw", meshName="m", normalK=S["K"], breakDistance=S["brk"], buildPrms=MeshGapBuildPrms(S["gap"])))
    for fs in S.get("tsave", []):
        cls = TriangleVectorFieldSaverPrms if fs[0] == "v" else TriangleScalarFieldSaverPrms
        pr = cls(meshName="m", fieldName=fs[1], fileName=fs[2], fileFormat=fs[3], beginTimeStep=0, endTimeStep=S.get("steps", 1), timeStepIncr=fs[4] if len(fs) > 4 else 1)
        (sim.addVectorTriangleSaveField if fs[0] == "v" else sim.addScalarTriangleSaveField)(pr)
    exec(S.get("extra", ""))
except Exception as e:
    print("EXC", type(e).__name__, e); sim.exit(); sys.exit(0)
every = S.get("every", 1)
class Pr(Runnable):
    def __init__(s): Runnable.__init__(s)
    def run(s):
        t = sim.getTimeStep()
        exec(S.get("pre", ""))
        if t % every: return
        for q in sorted(sim.getParticleList(), key=lambda q: q.getId()):
            print("t", t, "id", q.getId(), "v", repr(tuple(q.getVelocity())), "x", repr(tuple(q.getPosn())), "m", repr(q.getMass()))
pr = Pr(); sim.addPostTimeStepRunnable(pr)
sim.run()
