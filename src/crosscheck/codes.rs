//! One case, four codes: the [`PeerCode`] trait and what the codes share. Each code is one type
//! in its own module: [`esys::EsysDeck`] (an ESyS deck, for esys-rs and ESyS-Particle),
//! [`liggghts::Liggghts`] (an input script and its data file), [`yade::Yade`] (a Python script
//! and a CSV of particles). Each writes its inputs from the [`Case`], names its command, reads its
//! outputs back into one table type, [`Frames`], in the case frame, and says how to install it.
//!
//! What reaches a generated input is data: numbers formatted here from validated finite values,
//! and the case name only as a checked identifier in a comment line; the particles go through a
//! data file (`particles.geo`, `data.case`, `particles.csv`).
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

pub mod esys;
pub mod liggghts;
pub mod yade;

use super::case::{read_small, Case, MAX_GEO_BYTES};
use super::process::run_logged;
use crate::input::geo::{parse_geo, Geometry};
use crate::output::status::{self, RunStatus, State};
use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::process::Command;

/// Most particles a case may hold.
pub const MAX_PARTICLES: usize = 1_000_000;
/// Most rows (frames times particles) a run's outputs may hold in memory.
pub const MAX_ROWS: i64 = 50_000_000;
/// Largest output file read back (bytes).
const MAX_OUTPUT_BYTES: u64 = 1 << 30;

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

impl Particles {
    /// Radius and fixity by id.
    fn info(&self) -> HashMap<i64, (f64, bool)> {
        self.list.iter().map(|x| (x.0, (x.2, x.3))).collect()
    }
}

/// The case's particles, checked against what the case needs: two for a pair case, at least one
/// mobile grain for a column, every initial velocity and spin naming one of them.
pub fn particles(case: &Case, dir: &Path) -> Result<Particles, String> {
    let path = dir.join(&case.geo);
    let text = read_small(&path, MAX_GEO_BYTES).map_err(|e| case.error(None, "geo", &e))?;
    let src = crate::error::Source::new(path.display().to_string(), text);
    let g = parse_geo(&src).map_err(|e| e.to_string())?;
    let list: Vec<(i64, [f64; 3], f64, bool)> = g
        .particles
        .iter()
        .map(|p| (p.id, [p.pos.z, p.pos.x, p.pos.y], p.radius, p.tag == 1))
        .collect();
    let bad = |msg: String| Err(case.error(None, "geo", &format!("{}: {msg}", path.display())));
    if case.kind == "pair" && list.len() != 2 {
        return bad(format!(
            "a pair case needs 2 particles, found {}",
            list.len()
        ));
    }
    if case.kind == "column" && !list.iter().any(|x| !x.3) {
        return bad("a column case needs at least one mobile particle (tag 2)".into());
    }
    if list.len() > MAX_PARTICLES || list.len() as i64 * case.frames() > MAX_ROWS {
        return bad(format!(
            "{} particles in {} outputs is more than {MAX_ROWS} rows",
            list.len(),
            case.frames()
        ));
    }
    for (id, x, r, _) in &list {
        if !(r.is_finite() && *r > 0.0 && x.iter().all(|c| c.is_finite())) || *id < 0 {
            return bad(format!("particle {id} has a bad radius or position"));
        }
    }
    let mut seen = std::collections::HashSet::new();
    if let Some((id, ..)) = list.iter().find(|x| !seen.insert(x.0)) {
        return bad(format!("particle id {id} appears twice"));
    }
    for (key, l) in [
        ("velocities", &case.initial.velocities),
        ("spins", &case.initial.spins),
    ] {
        if let Some(v) = l.iter().find(|v| !seen.contains(&(v[0] as i64))) {
            return Err(case.error(
                Some("initial"),
                key,
                &format!(
                    "{key}: there is no particle {} in {}",
                    v[0] as i64, case.geo
                ),
            ));
        }
    }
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

/// A command to run in the code's folder, and how the report shows it.
pub struct Launch {
    pub cmd: Command,
    pub line: String,
}

/// One peer code of the cross-checker.
pub trait PeerCode {
    /// The code's name in case files and folder names.
    fn name(&self) -> &'static str;
    /// The input files for a case: (file name in the run folder, contents). Writes nothing.
    fn inputs(&self, case: &Case, p: &Particles) -> Result<Vec<(&'static str, String)>, String>;
    /// The command that runs the inputs in their folder.
    fn command(&self, case: &Case) -> Launch;
    /// The outputs a run left in `dir`, in the case frame.
    fn read_outputs(&self, case: &Case, p: &Particles, dir: &Path) -> Result<Frames, String>;
    /// The installed version.
    fn version(&self) -> String;
    /// Why the code cannot run here, with the install hint; None when it can.
    fn missing(&self) -> Option<String>;
}

/// The peer code of a name of [`super::CODES`]; esys-rs runs as `esys_rs_exe`.
pub fn peer(code: &str, esys_rs_exe: &Path) -> Option<Box<dyn PeerCode>> {
    match code {
        "esys-rs" => Some(Box::new(esys::EsysDeck::esys_rs(esys_rs_exe))),
        "esys-particle" => Some(Box::new(esys::EsysDeck::esys_particle())),
        "liggghts" => Some(Box::new(liggghts::Liggghts)),
        "yade" => Some(Box::new(yade::Yade)),
        _ => None,
    }
}

/// Every code's inputs of a case, in memory: (code, file, text).
pub fn all_inputs(
    case: &Case,
    p: &Particles,
) -> Result<Vec<(String, &'static str, String)>, String> {
    let mut out = Vec::new();
    for code in &case.codes {
        let peer = peer(code, Path::new("esys-rs"))
            .ok_or_else(|| case.error(None, "codes", &format!("unknown code {code:?}")))?;
        for (file, text) in peer.inputs(case, p)? {
            out.push((code.clone(), file, text));
        }
    }
    Ok(out)
}

/// `v`, when finite: a derived number about to be written into a generated input.
pub fn finite(what: &str, v: f64) -> Result<f64, String> {
    if v.is_finite() {
        Ok(v)
    } else {
        Err(format!(
            "the case gives {what} = {v}, which no generated input can carry"
        ))
    }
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

/// Why `bin` cannot run here, with the Debian install hint for `pkg`.
fn missing_binary(code: &str, bin: &str, pkg: &str) -> Option<String> {
    which(bin).is_none().then(|| {
        format!(
            "{code}: '{bin}' is not installed; install it with `apt-get install -y {pkg}` (Debian)"
        )
    })
}

/// An output file's text, bounded in size.
fn read_output(path: &Path) -> Result<String, String> {
    read_small(path, MAX_OUTPUT_BYTES)
}

/// The numbers of one output line, or an error naming the file and the line.
fn numbers(f: &Path, l: &str, want: usize) -> Result<Vec<f64>, String> {
    let v: Vec<f64> = l
        .split_whitespace()
        .map(|s| {
            s.parse::<f64>()
                .map_err(|_| format!("{}: not a number: {s}", f.display()))
        })
        .collect::<Result<_, _>>()?;
    if v.len() < want {
        return Err(format!(
            "{}: expected {want} columns, found '{l}'",
            f.display()
        ));
    }
    Ok(v)
}

/// A particle id written by a code as a number: a whole number that the case holds.
fn particle_id(f: &Path, v: f64, info: &HashMap<i64, (f64, bool)>) -> Result<i64, String> {
    let id = v as i64;
    if v.fract() != 0.0 || !info.contains_key(&id) {
        return Err(format!("{}: unknown particle id {v}", f.display()));
    }
    Ok(id)
}

/// A frame read from `f`: rows sorted by id, at most one per particle of the case (particles
/// that left the domain are gone from the outputs, as in ESyS).
fn frame(f: &Path, step: i64, mut rows: Vec<Row>, n: usize) -> Result<Frame, String> {
    rows.sort_by_key(|r| r.id);
    if let Some(w) = rows.windows(2).find(|w| w[0].id == w[1].id) {
        return Err(format!(
            "{}: particle {} appears twice",
            f.display(),
            w[0].id
        ));
    }
    if rows.len() > n {
        return Err(format!(
            "{}: {} rows for the case's {n} particles",
            f.display(),
            rows.len()
        ));
    }
    Ok(Frame { step, rows })
}

/// The files `PREFIX<step>.txt` of a folder, in step order (at most one per output of the case).
fn dump_files(case: &Case, dir: &Path, prefix: &str) -> Result<Vec<(i64, PathBuf)>, String> {
    let mut files: Vec<(i64, PathBuf)> = std::fs::read_dir(dir)
        .map_err(|e| format!("{}: {e}", dir.display()))?
        .filter_map(|e| e.ok())
        .filter_map(|e| {
            let n = e.file_name().into_string().ok()?;
            let step = n.strip_prefix(prefix)?.strip_suffix(".txt")?.parse().ok()?;
            Some((step, e.path()))
        })
        .collect();
    if files.len() as i64 > case.frames() {
        return Err(format!(
            "{}: {} files {prefix}*.txt, more than the case's {} outputs",
            dir.display(),
            files.len(),
            case.frames()
        ));
    }
    files.sort();
    Ok(files)
}

// ------------------------------------------------------------------------------ running ----

/// Read the outputs a finished earlier run of `code` left in `dir` (`--reuse`). A folder whose
/// run is marked unfinished (`esys-rs.status`) is refused. Its version, command and wall time
/// come from its `done.json`; a run without one is read with its timing marked unknown.
pub fn reuse(
    peer: &dyn PeerCode,
    case: &Case,
    p: &Particles,
    dir: &Path,
) -> Result<Option<RunResult>, String> {
    if !dir.join("run.log").exists() {
        return Ok(None);
    }
    status::require_complete(dir).map_err(|e| format!("--reuse: {e}"))?;
    let frames = peer.read_outputs(case, p, dir)?;
    // only a complete run: its last output is the last step
    if frames.frames.last().map(|f| f.step) != Some(case.last_output_step()) {
        return Ok(None);
    }
    let done: serde_json::Value = read_small(&dir.join("done.json"), 1 << 20)
        .ok()
        .and_then(|t| serde_json::from_str(&t).ok())
        .unwrap_or(serde_json::Value::Null);
    let field = |k: &str| done.get(k).and_then(|v| v.as_str()).map(String::from);
    Ok(Some(RunResult {
        code: peer.name().to_string(),
        version: field("version").unwrap_or_else(|| peer.version()),
        command: field("command").unwrap_or_else(|| "(reused run; command not recorded)".into()),
        wall_s: done
            .get("wall_s")
            .and_then(|v| v.as_f64())
            .unwrap_or(f64::NAN),
        frames,
        n_particles: p.list.len(),
    }))
}

/// Write the code's inputs in `dir`, run it (at most `limit_s` seconds), read its outputs. The
/// folder's `esys-rs.status` says `running` from the launch, `complete` once the outputs were
/// read, `incomplete: <why>` when anything failed.
pub fn run_code(
    peer: &dyn PeerCode,
    case: &Case,
    p: &Particles,
    dir: &Path,
    limit_s: f64,
) -> Result<RunResult, String> {
    let code = peer.name();
    std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    for (name, text) in peer.inputs(case, p)? {
        std::fs::write(dir.join(name), text)
            .map_err(|e| format!("{}: {e}", dir.join(name).display()))?;
    }
    let st = RunStatus::begin(dir, &format!("esys-rs compare: {code}, case {}", case.name))?;
    let r = run_and_read(peer, case, p, dir, limit_s);
    match &r {
        Ok(_) => st.complete()?,
        Err(e) => {
            let _ = st.incomplete(e);
        }
    }
    r
}

fn run_and_read(
    peer: &dyn PeerCode,
    case: &Case,
    p: &Particles,
    dir: &Path,
    limit_s: f64,
) -> Result<RunResult, String> {
    let code = peer.name();
    let launch = peer.command(case);
    let wall = run_logged(launch.cmd, dir, code, limit_s)?;
    // esys-rs writes its own status over ours: an unfinished run exits 0 only by mistake
    if let Some(State::Incomplete(why)) = status::read(dir)? {
        return Err(format!("{code}: the run says it is incomplete: {why}"));
    }
    let frames = peer.read_outputs(case, p, dir)?;
    if frames.frames.is_empty() {
        return Err(format!(
            "{code}: the run wrote no outputs in {}",
            dir.display()
        ));
    }
    Ok(RunResult {
        code: code.to_string(),
        version: peer.version(),
        command: launch.line,
        wall_s: wall,
        frames,
        n_particles: p.list.len(),
    })
}
