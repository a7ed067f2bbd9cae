//! One case, four codes: each code's input written from the [`Case`] (an ESyS deck for esys-rs
//! and ESyS-Particle, a LIGGGHTS input script with its data file, a YADE Python script), the run,
//! and its outputs read back into one table type, [`Frames`], in the case frame.
//!
//! Contact-law equivalence (../shared/research/peers.md §1): linear normal `Kn`, incremental
//! tangential `Ks` with the Coulomb cap `mu`, rolling `kr = beta Ks r^2` capped at `eta r Fn`:
//! - esys-rs: `RollingFrictionPrms` (mean radius); ESyS-Particle: `RotFrictionPrms` (it has no
//!   rolling law: a named difference when beta, eta > 0);
//! - LIGGGHTS 3.8.0: `hooke/stiffness`, `tangential history`, `rolling_friction epsd3` with
//!   `rmu = 2 eta` and `rollingStiffness = 4 beta (Ks/Kn)/rmu^2` (its reff = r1 r2/(r1+r2) makes
//!   this the law for equal spheres, the harmonic-mean radius otherwise);
//! - YADE 2023.02a: one `CohFrictMat` per particle with `young = Kn/r` (so kn = Kn for every
//!   pair), `poisson = Ks/Kn`, `alphaKr = beta`, `etaRoll = eta`, the incremental moment law
//!   (its kr uses r1 r2, its cap min(r1, r2));
//! - walls frictionless: esys-rs/ESyS `NRotElasticWallPrms` (stiffness `pi R normalK`: with
//!   `normalK = Kn/(pi r_mean)` it is Kn only for the mean radius, a named difference), LIGGGHTS
//!   `wall/gran` with kn = Kn and no friction, YADE fixed boxes with `FrictMat(frictionAngle=0)`
//!   and `kn = Kn`.

use super::case::Case;
use crate::input::geo::{read_geo, Geometry};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::process::Command;

#[derive(Debug, Clone, Copy)]
pub struct Row {
    pub id: i64,
    pub pos: [f64; 3],
    pub v: [f64; 3],
    pub w: [f64; 3],
    pub r: f64,
    pub m: f64,
    pub fixed: bool,
}

#[derive(Debug, Clone)]
pub struct Frame {
    pub step: i64,
    pub rows: Vec<Row>,
}

/// Every code's output, in the case frame, frames in step order, rows in id order.
#[derive(Debug, Clone, Default)]
pub struct Frames {
    pub frames: Vec<Frame>,
}

/// The particles of the case, in the case frame (id, position, radius, fixed).
pub struct Particles {
    pub list: Vec<(i64, [f64; 3], f64, bool)>,
    pub geo: Geometry,
}

pub fn particles(case: &Case, dir: &Path) -> Result<Particles, String> {
    let g = read_geo(&dir.join(&case.geo)).map_err(|e| e.to_string())?;
    let list = g
        .particles
        .iter()
        .map(|p| (p.id, [p.pos.z, p.pos.x, p.pos.y], p.radius, p.tag == 1))
        .collect();
    Ok(Particles { list, geo: g })
}

/// What a code run gave.
pub struct RunResult {
    pub code: String,
    pub version: String,
    pub command: String,
    pub wall_s: f64,
    pub frames: Frames,
    pub n_particles: usize,
}

/// The out-of-plane extent of the box: the periodic width, or the particles' extent with room.
fn y_extent(case: &Case, p: &Particles) -> (f64, f64) {
    if case.physics.width > 0.0 {
        return (0.0, case.physics.width);
    }
    let rmax = p.list.iter().map(|x| x.2).fold(0.0, f64::max);
    let lo = p
        .list
        .iter()
        .map(|x| x.1[1] - x.2)
        .fold(f64::INFINITY, f64::min);
    let hi = p
        .list
        .iter()
        .map(|x| x.1[1] + x.2)
        .fold(f64::NEG_INFINITY, f64::max);
    (lo - 4.0 * rmax, hi + 4.0 * rmax)
}

fn mass(case: &Case, r: f64) -> f64 {
    case.physics.rho * 4.0 / 3.0 * std::f64::consts::PI * r * r * r
}

fn mean_radius(p: &Particles) -> f64 {
    p.list.iter().map(|x| x.2).sum::<f64>() / p.list.len().max(1) as f64
}

/// Installed Debian package version, or None.
pub fn package_version(pkg: &str) -> Option<String> {
    let out = Command::new("dpkg-query")
        .args(["-W", "-f", "${Version}", pkg])
        .output()
        .ok()?;
    if out.status.success() && !out.stdout.is_empty() {
        Some(String::from_utf8_lossy(&out.stdout).into_owned())
    } else {
        None
    }
}

pub fn which(bin: &str) -> Option<PathBuf> {
    std::env::var_os("PATH").and_then(|paths| {
        std::env::split_paths(&paths)
            .map(|d| d.join(bin))
            .find(|p| p.is_file())
    })
}

/// Why a code cannot run here, with the install hint.
pub fn missing(code: &str) -> Option<String> {
    let (bin, pkg) = match code {
        "esys-particle" => ("esysparticle", "esys-particle"),
        "liggghts" => ("liggghts", "liggghts"),
        "yade" => ("yade", "yade"),
        _ => return None,
    };
    if which(bin).is_none() {
        return Some(format!(
            "{code}: '{bin}' is not installed; install it with `apt-get install -y {pkg}` (Debian)"
        ));
    }
    None
}

fn run_logged(mut cmd: Command, dir: &Path, what: &str) -> Result<f64, String> {
    let log = std::fs::File::create(dir.join("run.log")).map_err(|e| e.to_string())?;
    let t0 = std::time::Instant::now();
    let status = cmd
        .current_dir(dir)
        .stdin(std::process::Stdio::null())
        .stdout(log.try_clone().map_err(|e| e.to_string())?)
        .stderr(log)
        .status()
        .map_err(|e| format!("{what}: cannot start: {e}"))?;
    let wall = t0.elapsed().as_secs_f64();
    if !status.success() {
        let tail = std::fs::read_to_string(dir.join("run.log")).unwrap_or_default();
        let tail: Vec<&str> = tail.lines().rev().take(8).collect();
        return Err(format!(
            "{what} failed ({status}); last lines of {}:\n  {}",
            dir.join("run.log").display(),
            tail.into_iter().rev().collect::<Vec<_>>().join("\n  ")
        ));
    }
    Ok(wall)
}

// ---------------------------------------------------------------- ESyS deck (esys-rs, ESyS) ----

/// The ESyS deck of a case; with esys-rs it uses `RollingFrictionPrms`, in ESyS `RotFrictionPrms`.
pub fn esys_deck(case: &Case, p: &Particles) -> String {
    let ph = &case.physics;
    let periodic = ph.width > 0.0;
    let rmax = p.list.iter().map(|x| x.2).fold(0.0, f64::max);
    let (y0, y1) = y_extent(case, p);
    let [x0, x1, z0, z1] = ph.domain;
    let workers = if periodic { 2 } else { 1 };
    let mut d = String::new();
    let _ = writeln!(
        d,
        "# written by esys-rs compare for case '{}' (ESyS frame: X' = y, Y' = z, Z' = x)",
        case.name
    );
    d.push_str("from esys.lsm import *\nfrom esys.lsm.util import *\nimport esys.lsm as lsm\n");
    let _ = writeln!(
        d,
        "sim = LsmMpi(numWorkerProcesses={workers}, mpiDimList=[{workers}, 1, 1])"
    );
    let _ = writeln!(
        d,
        "sim.initNeighbourSearch(particleType=\"RotSphere\", gridSpacing={}, verletDist={})",
        2.0 * rmax + 2.0e-4,
        1.0e-4
    );
    let _ = writeln!(
        d,
        "sim.setTimeStepSize({:e})\nsim.setNumTimeSteps({})",
        ph.dt, ph.nsteps
    );
    let _ = writeln!(
        d,
        "sim.setSpatialDomain(bBox=BoundingBox(Vec3({y0:e}, {z0:e}, {x0:e}), Vec3({y1:e}, {z1:e}, {x1:e})), circDimList=[{}, False, False])",
        if periodic { "True" } else { "False" }
    );
    d.push_str("sim.readGeometry(\"particles.geo\")\n");
    let _ = writeln!(
        d,
        "sim.setParticleDensity(tag=1, mask=-1, Density={rho})\nsim.setParticleDensity(tag=2, mask=-1, Density={rho})",
        rho = ph.rho
    );
    if p.list.iter().any(|x| x.3) {
        d.push_str("sim.setParticleNonDynamic(1)\n");
    }
    if ph.g > 0.0 {
        let _ = writeln!(d, "sim.createInteractionGroup(GravityPrms(name=\"gravity\", acceleration=Vec3(0.0, {:e}, 0.0)))", -ph.g);
    }
    let (kn, ks, mu) = (ph.kn, case.ks(), ph.mu);
    let _ = writeln!(
        d,
        "if hasattr(lsm, \"RollingFrictionPrms\"):\n    sim.createInteractionGroup(RollingFrictionPrms(name=\"contacts\", normalK={kn:e}, dynamicMu={mu}, staticMu={mu}, shearK={ks:e}, beta={}, eta={}, scaling=False))\nelse:\n    sim.createInteractionGroup(RotFrictionPrms(name=\"contacts\", normalK={kn:e}, dynamicMu={mu}, staticMu={mu}, shearK={ks:e}, scaling=False, rigid=False, meanR_scaling=True))",
        ph.beta, ph.eta
    );
    let kw = kn / (std::f64::consts::PI * mean_radius(p));
    if ph.back_wall {
        let _ = writeln!(d, "sim.createWall(name=\"back\", posn=Vec3(0.0, 0.0, 0.0), normal=Vec3(0.0, 0.0, 1.0))\nsim.createInteractionGroup(NRotElasticWallPrms(name=\"back_int\", wallName=\"back\", normalK={kw:e}))");
    }
    if ph.floor_wall {
        let _ = writeln!(d, "sim.createWall(name=\"floor\", posn=Vec3(0.0, 0.0, 0.0), normal=Vec3(0.0, 1.0, 0.0))\nsim.createInteractionGroup(NRotElasticWallPrms(name=\"floor_int\", wallName=\"floor\", normalK={kw:e}))");
    }
    for v in &case.initial.velocities {
        let _ = writeln!(
            d,
            "sim.setParticleVelocity({}, Vec3({:e}, {:e}, {:e}))",
            v[0] as i64, v[2], v[3], v[1]
        );
    }
    for w in &case.initial.spins {
        let _ = writeln!(
            d,
            "sim.setParticleAngularVelocity({}, Vec3({:e}, {:e}, {:e}))",
            w[0] as i64, w[2], w[3], w[1]
        );
    }
    for (f, file) in [("velocity", "vel"), ("ang_velocity", "angvel")] {
        let _ = writeln!(
            d,
            "sim.createFieldSaver(ParticleVectorFieldSaverPrms(fieldName=\"{f}\", fileName=\"{file}\", fileFormat=\"RAW_WITH_ID\", beginTimeStep=0, endTimeStep={}, timeStepIncr={}))",
            ph.nsteps, ph.every
        );
    }
    d.push_str("sim.run()\n");
    d
}

fn read_esys_frames(case: &Case, p: &Particles, dir: &Path) -> Result<Frames, String> {
    let info: std::collections::HashMap<i64, (f64, bool)> =
        p.list.iter().map(|x| (x.0, (x.2, x.3))).collect();
    let mut frames = Vec::new();
    for k in 0.. {
        let (fv, fw) = (
            dir.join(format!("vel.{k}.dat")),
            dir.join(format!("angvel.{k}.dat")),
        );
        if !fv.exists() {
            break;
        }
        let parse = |f: &Path| -> Result<Vec<Vec<f64>>, String> {
            let t = std::fs::read_to_string(f).map_err(|e| format!("{}: {e}", f.display()))?;
            t.lines()
                .map(|l| {
                    l.split_whitespace()
                        .map(|s| {
                            s.parse::<f64>()
                                .map_err(|_| format!("{}: not a number: {s}", f.display()))
                        })
                        .collect()
                })
                .collect()
        };
        let (vr, wr) = (parse(&fv)?, parse(&fw)?);
        let mut rows = Vec::new();
        for (a, b) in vr.iter().zip(&wr) {
            let id = a[0] as i64;
            let (r, fixed) = info.get(&id).copied().unwrap_or((0.0, false));
            rows.push(Row {
                id,
                pos: [a[3], a[1], a[2]],
                v: [a[6], a[4], a[5]],
                w: [b[6], b[4], b[5]],
                r,
                m: mass(case, r),
                fixed,
            });
        }
        rows.sort_by_key(|r| r.id);
        frames.push(Frame {
            step: k * case.physics.every,
            rows,
        });
    }
    Ok(Frames { frames })
}

// ---------------------------------------------------------------------------- LIGGGHTS ----

pub fn liggghts_input(case: &Case, p: &Particles) -> (String, String) {
    let ph = &case.physics;
    let periodic = ph.width > 0.0;
    let [x0, x1, z0, z1] = ph.domain;
    let (y0, y1) = y_extent(case, p);
    let mut data = format!(
        "LIGGGHTS data file written by esys-rs compare, case {}\n\n{} atoms\n3 atom types\n\n{x0:e} {x1:e} xlo xhi\n{y0:e} {y1:e} ylo yhi\n{z0:e} {z1:e} zlo zhi\n\nAtoms\n\n",
        case.name,
        p.list.len()
    );
    for (id, x, r, fixed) in &p.list {
        // LIGGGHTS ids start at 1; types: 1 mobile, 2 fixed, 3 walls
        let _ = writeln!(
            data,
            "{} {} {:e} {:e} {:e} {:e} {:e}",
            id + 1,
            if *fixed { 2 } else { 1 },
            2.0 * r,
            ph.rho,
            x[0],
            x[1],
            x[2]
        );
    }
    // initial velocities and spins: the data file's Velocities section (id vx vy vz wx wy wz)
    data.push_str("\nVelocities\n\n");
    for (id, _, _, _) in &p.list {
        let find = |l: &[[f64; 4]]| {
            l.iter()
                .find(|v| v[0] as i64 == *id)
                .map_or([0.0; 3], |v| [v[1], v[2], v[3]])
        };
        let (v, w) = (find(&case.initial.velocities), find(&case.initial.spins));
        let _ = writeln!(
            data,
            "{} {:e} {:e} {:e} {:e} {:e} {:e}",
            id + 1,
            v[0],
            v[1],
            v[2],
            w[0],
            w[1],
            w[2]
        );
    }
    let (kn, ks, mu) = (ph.kn, case.ks(), ph.mu);
    let rolling = case.rolling();
    let mut s = String::new();
    let _ = writeln!(s, "# written by esys-rs compare for case '{}'", case.name);
    let _ = writeln!(
        s,
        "units si\natom_style granular\natom_modify map array\nboundary f {} f\nnewton off\ncommunicate single vel yes\nread_data data.case\nneighbor {:e} bin\nneigh_modify delay 0{}",
        if periodic { "p" } else { "f" },
        2.0e-4,
        if p.list.iter().any(|x| x.3) { " exclude type 2 2" } else { "" }
    );
    let nine = |v: f64| {
        std::iter::repeat_n(format!("{v:e}"), 9)
            .collect::<Vec<_>>()
            .join(" ")
    };
    let _ = writeln!(
        s,
        "fix m1 all property/global kn peratomtypepair 3 {}",
        nine(kn)
    );
    let _ = writeln!(
        s,
        "fix m2 all property/global kt peratomtypepair 3 {}",
        nine(ks)
    );
    let _ = writeln!(
        s,
        "fix m3 all property/global gamman peratomtypepair 3 {}",
        nine(0.0)
    );
    let _ = writeln!(
        s,
        "fix m4 all property/global gammat peratomtypepair 3 {}",
        nine(0.0)
    );
    let _ = writeln!(s, "fix m5 all property/global coefficientFriction peratomtypepair 3 {mu} {mu} 0 {mu} {mu} 0 0 0 0");
    let model = if rolling {
        // epsd3: kr = rollingStiffness kn rmu^2 reff^2, M_max = rmu reff Fn with reff = r1 r2/(r1+r2)
        let rmu = 2.0 * ph.eta;
        let crs = 4.0 * ph.beta * (ks / kn) / (rmu * rmu);
        let _ = writeln!(s, "fix m6 all property/global coefficientRollingFriction peratomtypepair 3 {rmu} {rmu} 0 {rmu} {rmu} 0 0 0 0");
        let _ = writeln!(
            s,
            "fix m7 all property/global coefficientRollingViscousDamping peratomtypepair 3 {}",
            nine(0.0)
        );
        let _ = writeln!(
            s,
            "fix m8 all property/global rollingStiffness scalar {crs}"
        );
        "model hooke/stiffness tangential history rolling_friction epsd3"
    } else {
        "model hooke/stiffness tangential history"
    };
    let _ = writeln!(
        s,
        "pair_style gran {model} tangential_damping off\npair_coeff * *\ntimestep {:e}",
        ph.dt
    );
    s.push_str("group mobile type 1\n");
    if ph.g > 0.0 {
        let _ = writeln!(s, "fix grav all gravity {} vector 0.0 0.0 -1.0", ph.g);
    }
    // model keywords after the primitive (peers.md §1.1)
    if ph.back_wall {
        let _ = writeln!(
            s,
            "fix wallA mobile wall/gran {model} primitive type 3 xplane 0.0 tangential_damping off"
        );
    }
    if ph.floor_wall {
        let _ = writeln!(
            s,
            "fix wallZ mobile wall/gran {model} primitive type 3 zplane 0.0 tangential_damping off"
        );
    }
    s.push_str("fix integr mobile nve/sphere\n");
    let _ = writeln!(
        s,
        "thermo {}\ndump d all custom {} dump.*.txt id x y z vx vy vz omegax omegay omegaz radius\ndump_modify d format \"%d %.12e %.12e %.12e %.12e %.12e %.12e %.12e %.12e %.12e %.12e\"\nrun {}",
        ph.every, ph.every, ph.nsteps
    );
    (s, data)
}

/// The files `PREFIX<step>.txt` of a folder, in step order.
fn dump_files(dir: &Path, prefix: &str) -> Result<Vec<(i64, PathBuf)>, String> {
    let mut files: Vec<(i64, PathBuf)> = std::fs::read_dir(dir)
        .map_err(|e| format!("{}: {e}", dir.display()))?
        .filter_map(|e| e.ok())
        .filter_map(|e| {
            let n = e.file_name().into_string().ok()?;
            let step = n.strip_prefix(prefix)?.strip_suffix(".txt")?.parse().ok()?;
            Some((step, e.path()))
        })
        .collect();
    files.sort();
    Ok(files)
}

fn read_liggghts_frames(case: &Case, p: &Particles, dir: &Path) -> Result<Frames, String> {
    let fixed: std::collections::HashMap<i64, bool> = p.list.iter().map(|x| (x.0, x.3)).collect();
    let mut frames = Vec::new();
    for (step, f) in dump_files(dir, "dump.")? {
        let t = std::fs::read_to_string(&f).map_err(|e| format!("{}: {e}", f.display()))?;
        let mut rows = Vec::new();
        let mut in_atoms = false;
        for l in t.lines() {
            if l.starts_with("ITEM: ATOMS") {
                in_atoms = true;
                continue;
            }
            if l.starts_with("ITEM:") {
                in_atoms = false;
                continue;
            }
            if !in_atoms {
                continue;
            }
            let v: Vec<f64> = l
                .split_whitespace()
                .filter_map(|s| s.parse().ok())
                .collect();
            if v.len() < 11 {
                return Err(format!("{}: expected 11 columns, found '{l}'", f.display()));
            }
            let id = v[0] as i64 - 1;
            rows.push(Row {
                id,
                pos: [v[1], v[2], v[3]],
                v: [v[4], v[5], v[6]],
                w: [v[7], v[8], v[9]],
                r: v[10],
                m: mass(case, v[10]),
                fixed: fixed.get(&id).copied().unwrap_or(false),
            });
        }
        rows.sort_by_key(|r| r.id);
        frames.push(Frame { step, rows });
    }
    Ok(Frames { frames })
}

// -------------------------------------------------------------------------------- YADE ----

pub fn yade_script(case: &Case, p: &Particles) -> (String, String) {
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
        ph.kn, case.ks(), ph.mu, ph.beta, ph.eta, ph.rho, ph.g, ph.dt, ph.nsteps, ph.every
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
    (s, csv)
}

fn read_yade_frames(case: &Case, p: &Particles, dir: &Path) -> Result<Frames, String> {
    let info: std::collections::HashMap<i64, (f64, bool)> =
        p.list.iter().map(|x| (x.0, (x.2, x.3))).collect();
    let mut frames = Vec::new();
    for (step, f) in dump_files(dir, "dump_")? {
        let t = std::fs::read_to_string(&f).map_err(|e| format!("{}: {e}", f.display()))?;
        let mut rows = Vec::new();
        for l in t.lines() {
            let v: Vec<f64> = l
                .split_whitespace()
                .filter_map(|s| s.parse().ok())
                .collect();
            if v.len() != 10 {
                return Err(format!("{}: expected 10 columns, found '{l}'", f.display()));
            }
            let id = v[0] as i64;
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
        rows.sort_by_key(|r| r.id);
        frames.push(Frame { step, rows });
    }
    Ok(Frames { frames })
}

// ------------------------------------------------------------------------------ running ----

/// Read the outputs a finished earlier run of `code` left in `dir` (`--reuse`). Its version,
/// command and wall time come from its `done.json`; a run without one (made before the
/// cross-checker wrote it) is read with its timing marked unknown.
pub fn reuse(
    code: &str,
    case: &Case,
    p: &Particles,
    dir: &Path,
) -> Result<Option<RunResult>, String> {
    if !dir.join("run.log").exists() {
        return Ok(None);
    }
    let frames = match code {
        "esys-rs" | "esys-particle" => read_esys_frames(case, p, dir)?,
        "liggghts" => read_liggghts_frames(case, p, dir)?,
        "yade" => read_yade_frames(case, p, dir)?,
        _ => return Ok(None),
    };
    // only a complete run: its last output is the last step
    if frames.frames.last().map(|f| f.step)
        != Some(case.physics.nsteps / case.physics.every * case.physics.every)
    {
        return Ok(None);
    }
    let done: serde_json::Value = std::fs::read_to_string(dir.join("done.json"))
        .ok()
        .and_then(|t| serde_json::from_str(&t).ok())
        .unwrap_or(serde_json::Value::Null);
    let version = done["version"]
        .as_str()
        .map(String::from)
        .unwrap_or_else(|| match code {
            "esys-rs" => env!("CARGO_PKG_VERSION").into(),
            c => package_version(c).unwrap_or_else(|| "?".into()),
        });
    Ok(Some(RunResult {
        code: code.to_string(),
        version,
        command: done["command"]
            .as_str()
            .unwrap_or("(reused run; command not recorded)")
            .to_string(),
        wall_s: done["wall_s"].as_f64().unwrap_or(f64::NAN),
        frames,
        n_particles: p.list.len(),
    }))
}

/// Write the code's inputs in `dir`, run it, read its outputs.
pub fn run_code(
    code: &str,
    case: &Case,
    p: &Particles,
    dir: &Path,
    esys_rs_exe: &Path,
) -> Result<RunResult, String> {
    std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    let w = |name: &str, text: &str| {
        std::fs::write(dir.join(name), text)
            .map_err(|e| format!("{}: {e}", dir.join(name).display()))
    };
    let n = p.list.len();
    let (version, command, wall, frames) = match code {
        "esys-rs" | "esys-particle" => {
            w("deck.py", &esys_deck(case, p))?;
            w("particles.geo", &crate::input::geo::write_geo(&p.geo))?;
            let (cmd, version, line) = if code == "esys-rs" {
                let mut c = Command::new(esys_rs_exe);
                c.args(["run", "--quiet", "deck.py"]);
                (
                    c,
                    env!("CARGO_PKG_VERSION").to_string(),
                    format!("{} run --quiet deck.py", esys_rs_exe.display()),
                )
            } else {
                let workers = if case.physics.width > 0.0 { 2 } else { 1 };
                let mut c = Command::new("mpirun");
                c.env("OMPI_ALLOW_RUN_AS_ROOT", "1")
                    .env("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1")
                    .args([
                        "--oversubscribe",
                        "-np",
                        &(workers + 1).to_string(),
                        "esysparticle",
                        "deck.py",
                    ]);
                (
                    c,
                    package_version("esys-particle").unwrap_or_else(|| "?".into()),
                    format!(
                        "mpirun --oversubscribe -np {} esysparticle deck.py",
                        workers + 1
                    ),
                )
            };
            let wall = run_logged(cmd, dir, code)?;
            (version, line, wall, read_esys_frames(case, p, dir)?)
        }
        "liggghts" => {
            let (input, data) = liggghts_input(case, p);
            w("in.case", &input)?;
            w("data.case", &data)?;
            let mut c = Command::new("liggghts");
            c.args(["-in", "in.case", "-log", "log.liggghts"]);
            let wall = run_logged(c, dir, code)?;
            (
                package_version("liggghts").unwrap_or_else(|| "?".into()),
                "liggghts -in in.case -log log.liggghts".into(),
                wall,
                read_liggghts_frames(case, p, dir)?,
            )
        }
        "yade" => {
            let (script, csv) = yade_script(case, p);
            w("case.py", &script)?;
            w("particles.csv", &csv)?;
            let mut c = Command::new("yade");
            c.args(["-j1", "-n", "-x", "case.py"]);
            let wall = run_logged(c, dir, code)?;
            (
                package_version("yade").unwrap_or_else(|| "?".into()),
                "yade -j1 -n -x case.py".into(),
                wall,
                read_yade_frames(case, p, dir)?,
            )
        }
        _ => return Err(format!("unknown code '{code}'")),
    };
    if frames.frames.is_empty() {
        return Err(format!(
            "{code}: the run wrote no outputs in {}",
            dir.display()
        ));
    }
    Ok(RunResult {
        code: code.to_string(),
        version,
        command,
        wall_s: wall,
        frames,
        n_particles: n,
    })
}
