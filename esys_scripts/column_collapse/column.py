# Granular column collapse in plane strain (the shared "column" case, ../../shared/bench/CASE.md),
# as an ESyS-Particle deck: runs unchanged in real ESyS (np = workers + 1, >= 2 workers along x because
# the out-of-plane direction is periodic) and in esys-rs.
#
# ESyS frame: X' = out-of-plane (periodic, width 10 mm), Y' = up, Z' = run-out. The settled packing
# (tag 1 = fixed rough floor, tag 2 = column) is read from a .geo; gate B is removed at t = 0 by not
# creating it; back wall A stays. Linear contacts with Coulomb friction (RotFriction, unscaled),
# no rolling resistance (ESyS has none).
#
# usage: esys-rs run column.py [small|bench] [NSTEPS] [LAYOUT] [GEO]
#   small: the CASE.md "physics" variant (5058 particles, Kn = 6e3 N/m, dt = 1.5e-6 s; rest at ~300000 steps)
#   bench: the CASE.md "bench" variant (18336 particles, Kn = 3e5 N/m, dt = 2e-7 s)
# Outputs (current folder): energies (e_kin*.dat), contacts.dat, wallA_force.dat, series.csv (front and
# height), final.csv (positions at the end) and report.md (run-out, height, energy budget).
import sys
import math
from esys.lsm import *
from esys.lsm.util import *

variant = sys.argv[1] if len(sys.argv) > 1 else "small"
if variant == "small":
    geo, Kn, dt, nsteps, zmax, ymax, Li, Hi = "small_settled.geo", 6.0e3, 1.5e-6, 300000, 0.155, 0.052, 0.02, 0.04
elif variant == "bench":
    geo, Kn, dt, nsteps, zmax, ymax, Li, Hi = "bench_settled.geo", 3.0e5, 2.0e-7, 20000, 0.305, 0.092, 0.04, 0.08
else:
    raise SystemExit("variant must be small or bench, not " + variant)
if len(sys.argv) > 2:
    nsteps = int(sys.argv[2])
if len(sys.argv) > 4:
    geo = sys.argv[4]
layout = sys.argv[3] if len(sys.argv) > 3 else "2"
# worker layout: N (N workers along x) or AxBxC; esys-rs runs any layout as one process
dims = [int(v) for v in layout.split("x")] if "x" in layout else [int(layout), 1, 1]
every = 1000 if nsteps >= 10000 else max(1, nsteps // 10)

rho, g, mu, floor_top, Rmean = 2650.0, 9.81, 0.5774, 0.002, 0.608e-3
sim = LsmMpi(numWorkerProcesses=dims[0] * dims[1] * dims[2], mpiDimList=dims)
sim.initNeighbourSearch(particleType="RotSphere", gridSpacing=2.5e-3, verletDist=2.0e-4)
sim.setTimeStepSize(dt)
sim.setNumTimeSteps(nsteps)
sim.setSpatialDomain(bBox=BoundingBox(Vec3(0.0, -0.005, -0.005), Vec3(0.01, ymax, zmax)), circDimList=[True, False, False])
sim.readGeometry(geo)
sim.setParticleDensity(tag=1, mask=-1, Density=rho)
sim.setParticleDensity(tag=2, mask=-1, Density=rho)
sim.setParticleNonDynamic(1)
sim.createInteractionGroup(GravityPrms(name="gravity", acceleration=Vec3(0.0, -g, 0.0)))
sim.createInteractionGroup(RotFrictionPrms(name="friction", normalK=Kn, dynamicMu=mu, staticMu=mu, shearK=0.9 * Kn, scaling=False, rigid=False, meanR_scaling=True))
sim.createWall(name="wallA", posn=Vec3(0.0, 0.0, 0.0), normal=Vec3(0.0, 0.0, 1.0))
# ESyS walls have stiffness pi R normalK; this gives Kn for the mean radius
sim.createInteractionGroup(NRotElasticWallPrms(name="wallA_int", wallName="wallA", normalK=Kn / (math.pi * Rmean)))

sim.createFieldSaver(TaggedParticleScalarFieldSaverPrms(fieldName="e_kin", fileName="e_kin.dat", fileFormat="SUM", beginTimeStep=0, endTimeStep=nsteps, timeStepIncr=every, tag=2, mask=-1))
sim.createFieldSaver(TaggedParticleScalarFieldSaverPrms(fieldName="e_kin_linear", fileName="e_kin_linear.dat", fileFormat="SUM", beginTimeStep=0, endTimeStep=nsteps, timeStepIncr=every, tag=2, mask=-1))
sim.createFieldSaver(TaggedParticleScalarFieldSaverPrms(fieldName="e_kin_rot", fileName="e_kin_rot.dat", fileFormat="SUM", beginTimeStep=0, endTimeStep=nsteps, timeStepIncr=every, tag=2, mask=-1))
sim.createFieldSaver(InteractionScalarFieldSaverPrms(interactionName="friction", fieldName="count", fileName="contacts.dat", fileFormat="SUM", beginTimeStep=0, endTimeStep=nsteps, timeStepIncr=every))
sim.createFieldSaver(WallVectorFieldSaverPrms(wallName="wallA", fieldName="Force", fileName="wallA_force.dat", fileFormat="RAW_SERIES", beginTimeStep=0, endTimeStep=nsteps, timeStepIncr=every))


def front_and_height(plist):
    """Front (Z' below which 99 % of the mobile mass lies), highest top, potential energy."""
    zs = []
    mass = 0.0
    ep = 0.0
    top = 0.0
    for p in plist:
        if p.getTag() == 2:
            c = p.getPosn()
            m = p.getMass()
            zs.append([c[2], m])
            mass += m
            ep += m * g * (c[1] - floor_top)
            if c[1] + p.getRad() > top:
                top = c[1] + p.getRad()
    zs.sort()
    acc = 0.0
    front = 0.0
    for z, m in zs:
        acc += m
        if acc >= 0.99 * mass:
            front = z
            break
    return front, top - floor_top, ep


class Monitor(Runnable):
    """Every `every` steps: t, T = t/sqrt(Hi/g), front, max height, Ep -> series.csv; at the end the
    final positions and report.md."""

    def __init__(self, sim, every):
        Runnable.__init__(self)
        self.sim = sim
        self.every = every
        self.out = open("series.csv", "w")
        self.out.write("step,t,T,x_front,h_max,Ep\n")
        self.ep0 = None

    def run(self):
        n = self.sim.getTimeStep()
        if n % self.every != 0 and n != self.sim.getNumTimeSteps():
            return
        plist = self.sim.getParticleList()
        front, h, ep = front_and_height(plist)
        if self.ep0 is None:
            self.ep0 = ep
        t = n * dt
        self.out.write("%d,%.6e,%.4f,%.6e,%.6e,%.6e\n" % (n, t, t / math.sqrt(Hi / g), front, h, ep))
        if n == self.sim.getNumTimeSteps():
            self.out.close()
            self.finish(plist, front, ep)

    def finish(self, plist, front, ep):
        f = open("final.csv", "w")
        f.write("id,x,y,z,r,fixed\n")
        hf = 0.0
        ek = 0.0
        for p in plist:
            c = p.getPosn()
            v = p.getVelocity()
            w = p.getAngularVelocity()
            m = p.getMass()
            r = p.getRad()
            # back to the case frame: x = Z', y = X', z = Y'
            f.write("%d,%.9e,%.9e,%.9e,%.9e,%d\n" % (p.getId(), c[2], c[0], c[1], r, 1 if p.getTag() == 1 else 0))
            if p.getTag() == 2:
                ek += 0.5 * m * (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]) + 0.2 * m * r * r * (w[0] * w[0] + w[1] * w[1] + w[2] * w[2])
                if c[2] < 0.002 and c[1] + r - floor_top > hf:
                    hf = c[1] + r - floor_top
        f.close()
        e0 = self.ep0
        rep = open("report.md", "w")
        rep.write("# Column collapse (%s variant), %d steps, t = %.4f s, T = %.2f\n\n" % (variant, self.sim.getNumTimeSteps(), self.sim.getNumTimeSteps() * dt, self.sim.getNumTimeSteps() * dt / math.sqrt(Hi / g)))
        rep.write("| quantity | value |\n|---|---|\n")
        rep.write("| particles | %d |\n" % len(plist))
        rep.write("| run-out Lf (99 %% mass front) | %.4f m |\n" % front)
        rep.write("| normalised run-out (Lf - Li)/Li | %.3f |\n" % ((front - Li) / Li))
        rep.write("| deposit height Hf (first 2 mm from wall A) | %.4f m |\n" % hf)
        rep.write("| Hf/Hi | %.3f |\n" % (hf / Hi))
        rep.write("| E0 (potential above the floor top) | %.6e J |\n" % e0)
        rep.write("| kinetic energy left | %.3e J |\n" % ek)
        rep.write("| dissipated fraction (E0 - Ep - Ek)/E0 | %.4f |\n" % ((e0 - ep - ek) / e0))
        rep.close()


monitor = Monitor(sim, every)
sim.addPostTimeStepRunnable(monitor)
monitor.run()
sim.run()
