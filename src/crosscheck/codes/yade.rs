//! YADE 2023.02a: a Python script (`case.py`) that reads the particles from `particles.csv`,
//! and its dumps `dump_<step>.txt` read back.
//!
//! The script is Python run with full rights (a lone `\r` ends a comment line there): the only
//! case text in it is the case name, a checked identifier, in the first comment line; everything
//! else is numbers formatted here and constant code.

use super::{
    dump_files, finite, frame, mass, missing_binary, numbers, package_version, particle_id,
    read_output, Frames, Launch, Particles, PeerCode, Row,
};
use crate::crosscheck::case::Case;
use std::fmt::Write as _;
use std::path::Path;
use std::process::Command;

pub struct Yade;

impl PeerCode for Yade {
    fn name(&self) -> &'static str {
        "yade"
    }

    fn inputs(&self, case: &Case, p: &Particles) -> Result<Vec<(&'static str, String)>, String> {
        let (s, csv) = script(case, p)?;
        Ok(vec![("case.py", s), ("particles.csv", csv)])
    }

    fn command(&self, _case: &Case) -> Launch {
        let mut cmd = Command::new("yade");
        cmd.args(["-j1", "-n", "-x", "case.py"]);
        Launch {
            cmd,
            line: "yade -j1 -n -x case.py".into(),
        }
    }

    fn read_outputs(&self, case: &Case, p: &Particles, dir: &Path) -> Result<Frames, String> {
        read_frames(case, p, dir)
    }

    fn version(&self) -> String {
        package_version("yade").unwrap_or_else(|| "?".into())
    }

    fn missing(&self) -> Option<String> {
        missing_binary(self.name(), "yade", "yade")
    }
}

/// The script (numbers formatted here) and the particles' CSV it reads.
fn script(case: &Case, p: &Particles) -> Result<(String, String), String> {
    let ph = &case.physics;
    let mut csv = String::from("id,x,y,z,r,fixed\n");
    for (id, x, r, fixed) in &p.list {
        let _ = writeln!(
            csv,
            "{id},{:e},{:e},{:e},{:e},{}",
            x[0], x[1], x[2], r, *fixed as i32
        );
    }
    let [x0, x1, z0, z1] = ph.domain;
    let periodic = ph.width > 0.0;
    let mut s = String::new();
    let _ = writeln!(s, "# written by esys-rs compare for case '{}'", case.name);
    s.push_str("import csv, math\nfrom yade import *\n");
    let _ = writeln!(
        s,
        "Kn, Ks, MU, BETA, ETA, RHO, G, DT, NSTEPS, EVERY = {:e}, {:e}, {}, {}, {}, {}, {}, {:e}, {}, {}",
        ph.kn, finite("Ks", case.ks())?, ph.mu, ph.beta, ph.eta, ph.rho, ph.g, ph.dt, ph.nsteps, ph.every
    );
    let _ = writeln!(
        s,
        "X0, Z0 = {:e}, {:e}   # shifts so no wall lies on a cell face (undone on output)",
        0.005 - x0,
        0.005 - z0
    );
    let _ = writeln!(
        s,
        "LX, LZ, W, PERIODIC = {:e}, {:e}, {:e}, {}",
        x1 - x0 + 0.01,
        z1 - z0 + 0.01,
        ph.width,
        if periodic { "True" } else { "False" }
    );
    s.push_str(r#"rows = list(csv.DictReader(open('particles.csv')))
if PERIODIC:
    O.periodic = True
    O.cell.setBox(LX, W, LZ)
wallMat = O.materials.append(FrictMat(young=Kn, poisson=0.0, frictionAngle=0.0, density=RHO))
MOB, FIX = 5, 6
ids = []
for r in rows:
    rad = float(r['r'])
    # young = Kn/r per particle: kn = 2 (E1 r1)(E2 r2)/(E1 r1 + E2 r2) = Kn for every pair
    m = O.materials.append(CohFrictMat(young=Kn / rad, poisson=Ks / Kn, frictionAngle=math.atan(MU), density=RHO,
                                       alphaKr=BETA, alphaKtw=0.0, etaRoll=ETA if BETA > 0 else -1.0, etaTwist=-1.0,
                                       momentRotationLaw=BETA > 0, isCohesive=False))
    fixed = int(r['fixed']) == 1
    y = float(r['y']) % W if PERIODIC else float(r['y'])
    b = utils.sphere((float(r['x']) + X0, y, float(r['z']) + Z0), rad, material=m, fixed=fixed, mask=FIX if fixed else MOB)
    ids.append((int(r['id']), O.bodies.append(b)))
BIG = 0.05
"#);
    if ph.back_wall {
        s.push_str("O.bodies.append(utils.box((X0 - 0.005, W / 2, LZ / 2), (0.005, BIG, LZ / 2), fixed=True, material=wallMat, mask=1))\n");
    }
    if ph.floor_wall {
        s.push_str("O.bodies.append(utils.box((LX / 2, W / 2, Z0 - 0.0025), (LX / 2, BIG, 0.0025), fixed=True, material=wallMat, mask=1))\n");
    }
    for v in &case.initial.velocities {
        let _ = writeln!(
            s,
            "O.bodies[dict(ids)[{}]].state.vel = Vector3({:e}, {:e}, {:e})",
            v[0] as i64, v[1], v[2], v[3]
        );
    }
    for w in &case.initial.spins {
        let _ = writeln!(
            s,
            "O.bodies[dict(ids)[{}]].state.angVel = Vector3({:e}, {:e}, {:e})",
            w[0] as i64, w[1], w[2], w[3]
        );
    }
    s.push_str(r#"def dump():
    with open('dump_%d.txt' % O.iter, 'w') as f:
        for (cid, b) in ids:
            st = O.bodies[b].state
            f.write('%d %.12e %.12e %.12e %.12e %.12e %.12e %.12e %.12e %.12e\n' % (cid, st.pos[0] - X0, st.pos[1], st.pos[2] - Z0,
                    st.vel[0], st.vel[1], st.vel[2], st.angVel[0], st.angVel[1], st.angVel[2]))
# the dump runs first in a step, so it sees the state after O.iter steps
O.engines = [PyRunner(command='dump()', iterPeriod=EVERY, initRun=True),
    ForceResetter(),
    InsertionSortCollider([Bo1_Sphere_Aabb(), Bo1_Box_Aabb()], allowBiggerThanPeriod=True, verletDist=1.0e-4, avoidSelfInteractionMask=2),
    InteractionLoop([Ig2_Sphere_Sphere_ScGeom6D(avoidGranularRatcheting=False), Ig2_Box_Sphere_ScGeom()],
        [Ip2_CohFrictMat_CohFrictMat_CohFrictPhys(),
         Ip2_FrictMat_FrictMat_FrictPhys(kn=MatchMaker(algo='val', val=Kn), ks=MatchMaker(algo='val', val=0.0))],
        [Law2_ScGeom6D_CohFrictPhys_CohesionMoment(useIncrementalForm=True, always_use_moment_law=True),
         Law2_ScGeom_FrictPhys_CundallStrack()]),
    NewtonIntegrator(damping=0.0, gravity=(0, 0, -G))]
O.dt = DT
O.run(NSTEPS, True)
if NSTEPS % EVERY == 0:
    dump()
"#);
    Ok((s, csv))
}

/// The dumps: id, position, velocity, spin (10 numbers a line), positions shifted back.
fn read_frames(case: &Case, p: &Particles, dir: &Path) -> Result<Frames, String> {
    let info = p.info();
    let mut frames = Vec::new();
    for (step, f) in dump_files(case, dir, "dump_")? {
        let t = read_output(&f)?;
        let mut rows = Vec::new();
        for l in t.lines() {
            let v = numbers(&f, l, 10)?;
            if v.len() != 10 {
                return Err(format!("{}: expected 10 columns, found '{l}'", f.display()));
            }
            let id = particle_id(&f, v[0], &info)?;
            let (r, fixed) = info.get(&id).copied().unwrap_or((0.0, false));
            let mut y = v[2];
            if case.physics.width > 0.0 {
                y = y.rem_euclid(case.physics.width);
            }
            rows.push(Row {
                id,
                pos: [v[1], y, v[3]],
                v: [v[4], v[5], v[6]],
                w: [v[7], v[8], v[9]],
                r,
                m: mass(case, r),
                fixed,
            });
        }
        frames.push(frame(&f, step, rows, p.list.len())?);
    }
    Ok(Frames { frames })
}
