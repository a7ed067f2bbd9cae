# Probe deck: run with
#   OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 mpirun --oversubscribe -np 2 esysparticle deck_mpi.py MODE
import sys, os
from esys.lsm import *
from esys.lsm.util import *
from esys.lsm.geometry import *
mode = sys.argv[1] if len(sys.argv) > 1 else "A"
out = "out_" + mode
os.makedirs(out, exist_ok=True)
def P(*a):
    print("[%s]" % mode, *a); sys.stdout.flush()
def TRY(label, fn):
    try:
        r = fn()
        P(label, "->", repr(r), "| type:", type(r).__name__)
        return r
    except Exception as e:
        P(label, "!!", type(e).__name__ + ":", str(e).replace("\n", "\n      "))
sim = LsmMpi(numWorkerProcesses=1, mpiDimList=[1,1,1])
sim.initNeighbourSearch(particleType="NRotSphere", gridSpacing=2.5, verletDist=0.5)
sim.setSpatialDomain(BoundingBox(Vec3(-10,-10,-10),Vec3(10,10,10)))
sim.setTimeStepSize(1e-4)
sim.setNumTimeSteps(10)
# 5 touching particles in a row, ids 0..4
for i in range(5):
    sim.createParticle(NRotSphere(id=i, posn=Vec3(i*1.0 - 2.0, 0, 0), radius=0.5, mass=1.0))
def bondsaver(name, tag):
    sim.createFieldSaver(InteractionScalarFieldSaverPrms(interactionName=name, fieldName="count", fileName=out+"/"+tag+"_count.dat", fileFormat="SUM", beginTimeStep=0, endTimeStep=10, timeStepIncr=5))
    sim.createFieldSaver(InteractionScalarFieldSaverPrms(interactionName=name, fieldName="potential_energy", fileName=out+"/"+tag+"_epot_raw.dat", fileFormat="RAW_WITH_ID", beginTimeStep=10, endTimeStep=10, timeStepIncr=1))
if mode == "A":
    TRY("createInteractionGroup(InteractionPrms())", lambda: sim.createInteractionGroup(InteractionPrms()))
    g = TRY("createInteractionGroup(NRotElasticPrms('elastic', 1.0, True))", lambda: sim.createInteractionGroup(NRotElasticPrms("elastic", 1.0, True)))
    if g is not None:
        TRY("g.getName()", lambda: g.getName())
        TRY("type(g).__mro__", lambda: [c.__name__ for c in type(g).__mro__])
        TRY("dir(g)", lambda: [x for x in dir(g) if not x.startswith('__')])
        TRY("str(g)", lambda: str(g))
    TRY("createFieldSaver(ParticleFieldSaverPrms(...))", lambda: sim.createFieldSaver(ParticleFieldSaverPrms("position", out+"/pfs.dat", "SUM", 0, 10, 1)))
    TRY("createFieldSaver(FieldSaverPrms(...))", lambda: sim.createFieldSaver(FieldSaverPrms("position", out+"/fs.dat", "SUM", 0, 10, 1)))
    TRY("createFieldSaver(InteractionFieldSaverPrms(...))", lambda: sim.createFieldSaver(InteractionFieldSaverPrms("elastic", "count", out+"/ifs.dat", "SUM", 0, 10, 1)))
    TRY("createFieldSaver(MaxTriggerPrms, ParticleVectorFieldSaverPrms)", lambda: sim.createFieldSaver(MaxTriggerPrms(1.0, 0.5, 3, 2), ParticleVectorFieldSaverPrms("velocity", out+"/trig_vel", "RAW_SERIES", 0, 10, 1)))
    bp = BuoyancyPrms("buoy", Vec3(0,-9.81,0), 1000.0, 5.0)
    bg = TRY("createBuoyancy(BuoyancyPrms)", lambda: sim.createBuoyancy(bp))
    if bg is not None: TRY("buoyancy group getName", lambda: bg.getName())
    TRY("createInteractionGroup(BuoyancyPrms)", lambda: sim.createInteractionGroup(BuoyancyPrms("buoy2", Vec3(0,-9.81,0), 1000.0, 5.0)))
    TRY("createConnections([(0,1)])", lambda: sim.createConnections([(0,1)]))
    TRY("createConnections(5)", lambda: sim.createConnections(5))
    TRY("createConnections([ParticleIdPair(0,1)])", lambda: sim.createConnections([ParticleIdPair(0,1)]))
    if os.environ.get("PROBE_VISIT") == "1":
        TRY("visitNodeRefs2d('nomesh', object())", lambda: sim.visitNodeRefs2d("nomesh", object()))
    if os.environ.get("PROBE_VISIT") == "2":
        TRY("visitRefStressPairs2d('nomesh', object())", lambda: sim.visitRefStressPairs2d("nomesh", object()))
    TRY("getNumParticles()", lambda: sim.getNumParticles())
elif mode == "B":  # connections first, then bond group with matching tag
    TRY("createConnections([TIC(0,1,5),TIC(2,3,5),TIC(1,2,7)])", lambda: sim.createConnections([TaggedIdConnection(0,1,5), TaggedIdConnection(2,3,5), TaggedIdConnection(1,2,7)]))
    bg = TRY("createInteractionGroup(NRotBondPrms('bonds', 1.0, 10.0, 5))", lambda: sim.createInteractionGroup(NRotBondPrms("bonds", 1.0, 10.0, 5)))
    if bg is not None:
        TRY("bg.getName()", lambda: bg.getName()); TRY("mro", lambda: [c.__name__ for c in type(bg).__mro__]); TRY("dir(bg)", lambda: [x for x in dir(bg) if not x.startswith('__')])
    bg7 = TRY("createInteractionGroup(NRotBondPrms('bonds7', 1.0, 10.0, 7))", lambda: sim.createInteractionGroup(NRotBondPrms("bonds7", 1.0, 10.0, 7)))
    bg9 = TRY("createInteractionGroup(NRotBondPrms('bonds9', 1.0, 10.0, 9))", lambda: sim.createInteractionGroup(NRotBondPrms("bonds9", 1.0, 10.0, 9)))
    bondsaver("bonds", "t5"); bondsaver("bonds7", "t7"); bondsaver("bonds9", "t9")
elif mode == "C":  # bond group first, then connections
    bg = TRY("createInteractionGroup(NRotBondPrms('bonds', 1.0, 10.0, 5))", lambda: sim.createInteractionGroup(NRotBondPrms("bonds", 1.0, 10.0, 5)))
    TRY("createConnections([TIC(0,1,5),TIC(2,3,5)])", lambda: sim.createConnections([TaggedIdConnection(0,1,5), TaggedIdConnection(2,3,5)]))
    bondsaver("bonds", "t5")
elif mode == "D":  # ConnectionFinder passed directly
    pl = [SimpleSphere(Vec3(i*1.0-2.0,0,0), 0.5, i) for i in range(5)]
    cf = ConnectionFinder(0.01, 5, pl)
    P("cf conns:", [(c.getId1(), c.getId2(), c.getTag()) for c in cf])
    TRY("createConnections(cf)", lambda: sim.createConnections(cf))
    TRY("createInteractionGroup(NRotBondPrms('bonds', 1.0, 10.0, 5))", lambda: sim.createInteractionGroup(NRotBondPrms("bonds", 1.0, 10.0, 5)))
    bondsaver("bonds", "t5")
elif mode == "E":  # duplicate + reversed + nonexistent ids
    TRY("createConnections([TIC(0,1,5),TIC(1,0,5),TIC(0,1,5),TIC(3,4,5),TIC(10,11,5),TIC(0,3,5)])", lambda: sim.createConnections([TaggedIdConnection(0,1,5), TaggedIdConnection(1,0,5), TaggedIdConnection(0,1,5), TaggedIdConnection(3,4,5), TaggedIdConnection(10,11,5), TaggedIdConnection(0,3,5)]))
    TRY("createInteractionGroup(NRotBondPrms('bonds', 1.0, 10.0, 5))", lambda: sim.createInteractionGroup(NRotBondPrms("bonds", 1.0, 10.0, 5)))
    bondsaver("bonds", "t5")
TRY("sim.run()", lambda: sim.run())
P("done")
