//! The ESyS deck of a case, run by esys-rs (`esys-rs run deck.py`, `RollingFrictionPrms`) and by
//! ESyS-Particle under mpirun (`RotFrictionPrms`: it has no rolling law), and the field savers'
//! `vel.N.dat`/`angvel.N.dat` read back.
//!
//! The deck is Python: the only text in it that comes from the case is the case name, a checked
//! identifier, in the first comment line; everything else is numbers formatted here and the
//! particles, which the deck reads from `particles.geo`.

use super::{
    finite, frame, mass, mean_radius, missing_binary, numbers, package_version, particle_id,
    read_output, y_extent, Frames, Launch, Particles, PeerCode, Row,
};
use crate::crosscheck::case::Case;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::process::Command;

/// The ESyS deck code: esys-rs (`exe`) or, without one, ESyS-Particle.
pub struct EsysDeck {
    esys_rs_exe: Option<PathBuf>,
}

impl EsysDeck {
    pub fn esys_rs(exe: &Path) -> EsysDeck {
        EsysDeck {
            esys_rs_exe: Some(exe.to_path_buf()),
        }
    }

    pub fn esys_particle() -> EsysDeck {
        EsysDeck { esys_rs_exe: None }
    }
}

/// ESyS runs a periodic case on two workers (it splits the box along the periodic X').
fn workers(case: &Case) -> usize {
    if case.physics.width > 0.0 {
        2
    } else {
        1
    }
}

impl PeerCode for EsysDeck {
    fn name(&self) -> &'static str {
        if self.esys_rs_exe.is_some() {
            "esys-rs"
        } else {
            "esys-particle"
        }
    }

    fn inputs(&self, case: &Case, p: &Particles) -> Result<Vec<(&'static str, String)>, String> {
        Ok(vec![
            ("deck.py", deck(case, p)?),
            ("particles.geo", crate::input::geo::write_geo(&p.geo)),
        ])
    }

    fn command(&self, case: &Case) -> Launch {
        match &self.esys_rs_exe {
            Some(exe) => {
                let mut cmd = Command::new(exe);
                cmd.args(["run", "--quiet", "deck.py"]);
                Launch {
                    cmd,
                    line: format!("{} run --quiet deck.py", exe.display()),
                }
            }
            None => {
                let np = (workers(case) + 1).to_string();
                let mut cmd = Command::new("mpirun");
                cmd.env("OMPI_ALLOW_RUN_AS_ROOT", "1")
                    .env("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1")
                    .args(["--oversubscribe", "-np", &np, "esysparticle", "deck.py"]);
                Launch {
                    cmd,
                    line: format!("mpirun --oversubscribe -np {np} esysparticle deck.py"),
                }
            }
        }
    }

    fn read_outputs(&self, case: &Case, p: &Particles, dir: &Path) -> Result<Frames, String> {
        read_frames(case, p, dir)
    }

    fn version(&self) -> String {
        match self.esys_rs_exe {
            Some(_) => env!("CARGO_PKG_VERSION").to_string(),
            None => package_version("esys-particle").unwrap_or_else(|| "?".into()),
        }
    }

    fn missing(&self) -> Option<String> {
        match self.esys_rs_exe {
            Some(_) => None,
            None => missing_binary(self.name(), "esysparticle", "esys-particle"),
        }
    }
}

/// The ESyS deck of a case; with esys-rs it uses `RollingFrictionPrms`, in ESyS `RotFrictionPrms`.
pub fn deck(case: &Case, p: &Particles) -> Result<String, String> {
    let ph = &case.physics;
    let periodic = ph.width > 0.0;
    let rmax = p.list.iter().map(|x| x.2).fold(0.0, f64::max);
    let (y0, y1) = y_extent(case, p);
    let (y0, y1) = (
        finite("the box's y min", y0)?,
        finite("the box's y max", y1)?,
    );
    let [x0, x1, z0, z1] = ph.domain;
    let workers = workers(case);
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
        finite("gridSpacing", 2.0 * rmax + 2.0e-4)?,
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
    let (kn, ks, mu) = (ph.kn, finite("Ks", case.ks())?, ph.mu);
    let _ = writeln!(
        d,
        "if hasattr(lsm, \"RollingFrictionPrms\"):\n    sim.createInteractionGroup(RollingFrictionPrms(name=\"contacts\", normalK={kn:e}, dynamicMu={mu}, staticMu={mu}, shearK={ks:e}, beta={}, eta={}, scaling=False))\nelse:\n    sim.createInteractionGroup(RotFrictionPrms(name=\"contacts\", normalK={kn:e}, dynamicMu={mu}, staticMu={mu}, shearK={ks:e}, scaling=False, rigid=False, meanR_scaling=True))",
        ph.beta, ph.eta
    );
    let kw = finite(
        "the wall stiffness",
        kn / (std::f64::consts::PI * mean_radius(p)),
    )?;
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
    Ok(d)
}

/// `vel.N.dat` and `angvel.N.dat` (RAW_WITH_ID: id, position, vector), N = 0, 1, ... up to the
/// case's last output.
fn read_frames(case: &Case, p: &Particles, dir: &Path) -> Result<Frames, String> {
    let info = p.info();
    let mut frames = Vec::new();
    for k in 0..case.frames() {
        let (fv, fw) = (
            dir.join(format!("vel.{k}.dat")),
            dir.join(format!("angvel.{k}.dat")),
        );
        if !fv.exists() {
            break;
        }
        let parse = |f: &Path| -> Result<Vec<Vec<f64>>, String> {
            let t = read_output(f)?;
            t.lines().map(|l| numbers(f, l, 7)).collect()
        };
        let (vr, wr) = (parse(&fv)?, parse(&fw)?);
        if vr.len() != wr.len() {
            return Err(format!(
                "{} has {} rows, {} has {}",
                fv.display(),
                vr.len(),
                fw.display(),
                wr.len()
            ));
        }
        let mut rows = Vec::new();
        for (a, b) in vr.iter().zip(&wr) {
            let id = particle_id(&fv, a[0], &info)?;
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
        frames.push(frame(&fv, k * case.physics.every, rows, p.list.len())?);
    }
    Ok(Frames { frames })
}
