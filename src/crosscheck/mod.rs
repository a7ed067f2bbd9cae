//! The cross-checker (`esys-rs compare CASE.toml --out DIR`): one case run in esys-rs,
//! ESyS-Particle, LIGGGHTS and YADE ([`codes`]), every code's outputs read into one table type and
//! measured the same way (the analysis module's front and profile), compared with each other, with
//! the analytic solution of two-particle cases and with the stored reference outputs in
//! `reference_data/<code>/<case>/`, and reported (`report.html`, `report.md`, `summary.json`).
//!
//! Checks: scalars by relative error, time-aligned curves by relative L2 error over the common
//! output steps. Codes whose law differs from the case's (ESyS without rolling resistance) are
//! reported but left out of the cross-code checks of the quantities the difference affects, and
//! the report names every such difference.
//!
//! Everything read (the case, stored references, reused run folders) is data from anyone: it is
//! validated with located errors before anything is written, never becomes code in a generated
//! input, never names a path outside `reference_data/`, and is escaped in the reports. Each code
//! runs in its own process group under a time limit ([`process`]).

pub mod case;
pub mod codes;
pub mod process;
mod report;

use crate::analysis::column::{front, profile, Grain};
use case::Case;
use codes::{Frames, Particles, PeerCode, RunResult};
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

pub const CODES: &[&str] = &["esys-rs", "esys-particle", "liggghts", "yade"];

/// One code's measurements: scalars and time series (x = T or t, y = value).
#[derive(Debug, Clone, Default, Serialize, Deserialize)]
pub struct Metrics {
    #[serde(deserialize_with = "nan_map")]
    pub scalars: BTreeMap<String, f64>,
    pub series: BTreeMap<String, Vec<(f64, f64)>>,
}

#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct CodeSummary {
    pub version: String,
    pub command: String,
    pub wall_s: f64,
    pub particle_steps_per_s: f64,
    /// "run" (this invocation or one reused with --reuse) or "stored" (reference_data, the code
    /// is not installed here).
    pub source: String,
    /// NaN (a quantity not defined in this run, e.g. the time of rest of a run that did not
    /// stop) is written as JSON null and read back as NaN.
    #[serde(deserialize_with = "nan_map")]
    pub metrics: BTreeMap<String, f64>,
    #[serde(skip)]
    pub full: Metrics,
}

fn nan_map<'de, D: serde::Deserializer<'de>>(d: D) -> Result<BTreeMap<String, f64>, D::Error> {
    let m: BTreeMap<String, Option<f64>> = Deserialize::deserialize(d)?;
    Ok(m.into_iter()
        .map(|(k, v)| (k, v.unwrap_or(f64::NAN)))
        .collect())
}

#[derive(Debug, Clone, Serialize)]
pub struct Check {
    pub metric: String,
    pub codes: Vec<String>,
    pub value: f64,
    pub tolerance: f64,
    pub pass: bool,
}

impl Check {
    /// A check that `value` (a relative error) is within `tolerance`.
    fn new(metric: String, codes: Vec<String>, value: f64, tolerance: f64) -> Check {
        Check {
            metric,
            codes,
            value,
            tolerance,
            pass: value <= tolerance,
        }
    }
}

#[derive(Debug, Clone, Serialize)]
pub struct Summary {
    pub case: String,
    pub codes: BTreeMap<String, CodeSummary>,
    pub checks: Vec<Check>,
    #[serde(skip)]
    pub notes: Vec<String>,
    #[serde(skip)]
    pub description: String,
    #[serde(skip)]
    pub kind: String,
}

fn to_grains(f: &codes::Frame) -> Vec<Grain> {
    f.rows
        .iter()
        .filter(|r| !r.fixed)
        .map(|r| Grain {
            id: r.id,
            x: r.pos[0],
            y: r.pos[1],
            z: r.pos[2],
            v: r.v,
            r: r.r,
            m: r.m,
        })
        .collect()
}

/// The measurements of one code's frames: an error when there are none, or when a pair case's
/// frame lacks one of its two particles.
pub fn measure(case: &Case, fr: &Frames) -> Result<Metrics, String> {
    let (Some(first), Some(last)) = (fr.frames.first(), fr.frames.last()) else {
        return Err("no output frames to measure".into());
    };
    if case.kind == "column" {
        Ok(measure_column(case, fr, first, last))
    } else {
        measure_pair(case, fr, last)
    }
}

/// The potential, translational and rotational kinetic energies of a frame's mobile grains.
fn energies(case: &Case, f: &codes::Frame) -> (f64, f64, f64) {
    let ph = &case.physics;
    let (mut ep, mut ekt, mut ekr) = (0.0, 0.0, 0.0);
    for r in f.rows.iter().filter(|r| !r.fixed) {
        ep += r.m * ph.g * (r.pos[2] - case.floor_top);
        ekt += 0.5 * r.m * (r.v[0] * r.v[0] + r.v[1] * r.v[1] + r.v[2] * r.v[2]);
        ekr += 0.5 * 0.4 * r.m * r.r * r.r * (r.w[0] * r.w[0] + r.w[1] * r.w[1] + r.w[2] * r.w[2]);
    }
    (ep, ekt, ekr)
}

/// A column's energies, front and deposit.
fn measure_column(case: &Case, fr: &Frames, first: &codes::Frame, last: &codes::Frame) -> Metrics {
    let mut m = Metrics::default();
    let ph = &case.physics;
    let energies = |f: &codes::Frame| energies(case, f);
    let g0 = to_grains(first);
    let hi = g0.iter().map(|g| g.z + g.r).fold(0.0, f64::max) - case.floor_top;
    let ts = (hi / ph.g).sqrt();
    let (ep0, ekt0, ekr0) = energies(first);
    let e0 = ep0 + ekt0 + ekr0;
    let li = case.li;
    let mut peak = (0.0, 0.0);
    let mut eks = Vec::new();
    for f in &fr.frames {
        let t = f.step as f64 * ph.dt / ts;
        let (ep, ekt, ekr) = energies(f);
        let g = to_grains(f);
        let push =
            |m: &mut Metrics, k: &str, v: f64| m.series.entry(k.into()).or_default().push((t, v));
        push(&mut m, "Ep/E0", ep / e0);
        push(&mut m, "Ek_trans/E0", ekt / e0);
        push(&mut m, "Ek_rot/E0", ekr / e0);
        push(&mut m, "E_diss/E0", (e0 - ep - ekt - ekr) / e0);
        push(&mut m, "front (x-Li)/Li", (front(&g, 0.99) - li) / li);
        if ekt + ekr > peak.1 {
            peak = (t, ekt + ekr);
        }
        eks.push((t, ekt + ekr));
    }
    let gl = to_grains(last);
    let lf = front(&gl, 0.99);
    let pr = profile(&gl, case.floor_top, 2.0e-3, ph.domain[1]);
    let hf = pr.iter().map(|p| p.1).fold(0.0, f64::max);
    m.series.insert("final profile h (m) vs x (m)".into(), pr);
    let (ep, ekt, ekr) = energies(last);
    let s = &mut m.scalars;
    s.insert("runout_normalised".into(), (lf - li) / li);
    s.insert("aspect_ratio".into(), hi / li);
    s.insert("hf".into(), hf);
    s.insert("hf_over_li".into(), hf / li);
    s.insert("ediss_fraction".into(), (e0 - ep - ekt - ekr) / e0);
    s.insert("e0".into(), e0);
    s.insert("t_peak_ek".into(), peak.0);
    s.insert("ek_peak_fraction".into(), peak.1 / e0);
    let mut rest = f64::NAN;
    for &(t, e) in eks.iter().rev() {
        if e >= 0.01 * peak.1 {
            break;
        }
        rest = t;
    }
    s.insert("t_rest".into(), rest);
    s.insert("t_end".into(), last.step as f64 * ph.dt / ts);
    m
}

/// The first two rows of a frame (a pair case's two particles).
fn pair_rows(f: &codes::Frame) -> Result<(&codes::Row, &codes::Row), String> {
    match f.rows.as_slice() {
        [a, b] => Ok((a, b)),
        _ => Err(format!(
            "the output of step {} holds {} of the pair's 2 particles (one left the domain?)",
            f.step,
            f.rows.len()
        )),
    }
}

/// A pair's trajectories and the collision's outcome.
fn measure_pair(case: &Case, fr: &Frames, last: &codes::Frame) -> Result<Metrics, String> {
    let mut m = Metrics::default();
    let ph = &case.physics;
    for f in &fr.frames {
        let t = f.step as f64 * ph.dt;
        let (a, b) = pair_rows(f)?;
        let d = ((a.pos[0] - b.pos[0]).powi(2)
            + (a.pos[1] - b.pos[1]).powi(2)
            + (a.pos[2] - b.pos[2]).powi(2))
        .sqrt();
        let push =
            |m: &mut Metrics, k: &str, v: f64| m.series.entry(k.into()).or_default().push((t, v));
        push(&mut m, "vx of particle 0 (m/s)", a.v[0]);
        push(&mut m, "vz of particle 0 (m/s)", a.v[2]);
        push(&mut m, "wy of particle 0 (rad/s)", a.w[1]);
        push(&mut m, "overlap (m)", a.r + b.r - d);
    }
    let (a, b) = pair_rows(last)?;
    let s = &mut m.scalars;
    for (k, v) in [
        ("final_vx0", a.v[0]),
        ("final_vz0", a.v[2]),
        ("final_wy0", a.w[1]),
        ("final_vx1", b.v[0]),
        ("final_wy1", b.w[1]),
    ] {
        s.insert(k.into(), v);
    }
    let ov = m.series.get("overlap (m)").cloned().unwrap_or_default();
    let maxov = ov.iter().map(|p| p.1).fold(f64::NEG_INFINITY, f64::max);
    m.scalars.insert("max_overlap".into(), maxov);
    let touching: Vec<f64> = ov.iter().filter(|p| p.1 > 0.0).map(|p| p.0).collect();
    if let (Some(t0), Some(t1)) = (touching.first(), touching.last()) {
        m.scalars.insert(
            "contact_time_span".into(),
            t1 - t0 + case.physics.every as f64 * ph.dt,
        );
    }
    Ok(m)
}

/// Analytic solutions of pair cases (the metrics they predict).
fn analytic(case: &Case, p: &codes::Particles) -> Option<(String, BTreeMap<String, f64>)> {
    let kind = case.analytic.as_deref()?;
    match kind {
        "head_on" => {
            // equal linear springs, no damping: e = 1, the velocities along the line of centres are
            // exchanged; max overlap v_rel sqrt(m_eff/Kn); contact time pi sqrt(m_eff/Kn)
            let [(id0, _, r0, _), (id1, _, r1, _)] = p.list.get(..2)? else {
                return None;
            };
            let (r0, r1) = (*r0, *r1);
            let m0 = case.physics.rho * 4.0 / 3.0 * std::f64::consts::PI * r0.powi(3);
            let m1 = case.physics.rho * 4.0 / 3.0 * std::f64::consts::PI * r1.powi(3);
            let meff = m0 * m1 / (m0 + m1);
            let v = |id: i64| {
                case.initial
                    .velocities
                    .iter()
                    .find(|v| v[0] as i64 == id)
                    .map_or(0.0, |v| v[1])
            };
            let (u0, u1) = (v(*id0), v(*id1));
            let mut s = BTreeMap::new();
            s.insert(
                "final_vx0".into(),
                (m0 * u0 + m1 * u1 - m1 * (u0 - u1)) / (m0 + m1),
            );
            s.insert(
                "final_vx1".into(),
                (m0 * u0 + m1 * u1 + m0 * (u0 - u1)) / (m0 + m1),
            );
            s.insert(
                "max_overlap".into(),
                (u0 - u1).abs() * (meff / case.physics.kn).sqrt(),
            );
            Some(("analytic: linear elastic head-on collision".into(), s))
        }
        _ => None,
    }
}

fn rel_err(a: f64, b: f64) -> f64 {
    let s = b.abs().max(1e-300);
    (a - b).abs() / s
}

/// Relative L2 difference of two curves on their common abscissae.
pub fn curve_l2(a: &[(f64, f64)], b: &[(f64, f64)]) -> Option<(f64, f64)> {
    let mut num = 0.0;
    let mut den = 0.0;
    let mut maxd: f64 = 0.0;
    let mut n = 0;
    for (x, y) in a {
        // the same output step; the abscissae can differ in the last printed digits (T uses each
        // code's printed initial height)
        if let Some((_, yb)) = b
            .iter()
            .find(|(xb, _)| (xb - x).abs() <= 1e-5 * x.abs().max(1e-12))
        {
            num += (y - yb).powi(2);
            den += yb * yb;
            maxd = maxd.max((y - yb).abs());
            n += 1;
        }
    }
    (n > 1 && den > 0.0).then(|| ((num / den).sqrt(), maxd))
}

/// The scalars compared across codes and the default relative tolerance of each.
fn compared(case: &Case) -> Vec<(&'static str, f64, bool)> {
    // (metric, default tolerance, affected by the law ESyS lacks)
    if case.kind == "column" {
        vec![
            ("runout_normalised", 0.05, true),
            ("hf", 0.05, true),
            ("ediss_fraction", 0.05, true),
            ("t_peak_ek", 0.10, true),
        ]
    } else {
        vec![
            ("final_vx0", 1e-3, false),
            ("final_vx1", 1e-3, false),
            ("max_overlap", 1e-2, false),
            ("final_wy0", 0.05, true),
        ]
    }
}

/// `reference_data/<code>/<case>/` under `root`: a code of [`CODES`] and a checked case name, so
/// the path stays inside `reference_data/`; [`inside_reference_data`] also checks where it leads.
fn reference_dir(root: &Path, code: &str, case: &case::CaseName) -> Result<PathBuf, String> {
    if !CODES.contains(&code) {
        return Err(format!("unknown code '{code}'"));
    }
    Ok(root.join("reference_data").join(code).join(case.as_str()))
}

/// `Ok` when `rd` (existing) resolves, symbolic links followed, to a folder inside
/// `root/reference_data/`.
fn inside_reference_data(root: &Path, rd: &Path) -> Result<(), String> {
    let base = root.join("reference_data");
    let canon = |p: &Path| {
        p.canonicalize()
            .map_err(|e| format!("{}: {e}", p.display()))
    };
    let (b, r) = (canon(&base)?, canon(rd)?);
    if r.starts_with(&b) && r != b {
        Ok(())
    } else {
        Err(format!(
            "{}: leads to {}, outside {}; a stored reference must stay inside reference_data/",
            rd.display(),
            r.display(),
            b.display()
        ))
    }
}

/// How to run a case.
pub struct Options<'a> {
    /// The esys-rs binary that runs the decks.
    pub esys_rs_exe: &'a Path,
    /// The folder holding reference_data/.
    pub repo_root: &'a Path,
    /// Write this run's outputs as the stored references.
    pub store_reference: bool,
    /// Folders of earlier complete runs to read instead of running.
    pub reuse: &'a [PathBuf],
    /// Run only these codes of the case.
    pub only: Option<&'a [String]>,
    /// Use these codes' stored references instead of running them.
    pub stored: &'a [String],
    /// Each code's wall-clock limit (s), over the case's `time_limit` and its default.
    pub time_limit_s: Option<f64>,
}

/// Load and check a case without running anything or writing any file: the case's values, its
/// particles and every code's generated inputs (in memory). Returns a one-line summary.
pub fn check_case(path: &Path) -> Result<String, String> {
    let (case, parts, bytes) = load_checked(path)?;
    Ok(format!(
        "{}: case {} ({}): {} particles, {} steps, {} outputs; inputs for {} generated ({bytes} bytes); nothing run",
        path.display(),
        case.name,
        case.kind,
        parts.list.len(),
        case.physics.nsteps,
        case.frames(),
        case.codes.join(", ")
    ))
}

/// The validated case, its particles and the size of every code's inputs (generated in memory).
fn load_checked(path: &Path) -> Result<(Case, Particles, usize), String> {
    let (case, dir) = Case::load(path)?;
    let parts = codes::particles(&case, &dir)?;
    let inputs = codes::all_inputs(&case, &parts)?;
    let bytes = inputs.iter().map(|(_, _, t)| t.len()).sum();
    Ok((case, parts, bytes))
}

/// The case restricted to `--codes`, with `--stored` and the time limit checked.
fn select_codes(case: &mut Case, case_path: &Path, o: &Options) -> Result<(), String> {
    for c in o.stored {
        if !CODES.contains(&c.as_str()) {
            return Err(format!(
                "--stored: unknown code '{c}' (codes: {})",
                CODES.join(", ")
            ));
        }
    }
    if let Some(t) = o.time_limit_s {
        if !(t.is_finite() && t > 0.0 && t <= 1e7) {
            return Err(format!(
                "--time-limit must be a number of seconds > 0 and at most 1e7, found {t}"
            ));
        }
    }
    if let Some(only) = o.only {
        for c in only {
            if !case.codes.contains(c) {
                return Err(format!(
                    "{}: the case has no code '{c}' (codes: {})",
                    case_path.display(),
                    case.codes.join(", ")
                ));
            }
        }
        case.codes.retain(|c| only.contains(c));
    }
    Ok(())
}

/// The named differences and caveats every report of the case carries.
fn case_notes(case: &Case) -> Vec<String> {
    let mut notes = Vec::new();
    if case.rolling() && case.codes.iter().any(|c| c == "esys-particle") {
        notes.push("ESyS-Particle 2.3.5 has no rolling resistance: it runs RotFrictionPrms (beta = eta = 0) and is left out of the cross-code checks of quantities rolling affects.".to_string());
    }
    if case.physics.back_wall || case.physics.floor_wall {
        notes.push("ESyS-Particle (and esys-rs, which reproduces it) scale wall stiffness with the radius, k = pi R normalK; with normalK = Kn/(pi r_mean) a wall has Kn only for the mean radius, LIGGGHTS and YADE use Kn for every sphere.".to_string());
    }
    if case.kind == "column" {
        notes.push("Trajectory noise: a granular flow is chaotic, so two runs of the same code that differ only in summation order (esys-rs with other neighbour-search settings) or in box details (YADE here and in the peers dossier) end with 99 % fronts a few per cent apart (on column_physics: esys-rs 2.94 and 2.98, YADE 3.18 and 3.09). Code-to-code gaps of that size are within this noise; E_diss/E0 and Hf are far less sensitive than the front.".to_string());
    }
    if case.rolling() {
        notes.push("Rolling radius: esys-rs uses the pair's mean radius, LIGGGHTS epsd3 (rmu = 2 eta) the harmonic mean 2 r1 r2/(r1+r2), YADE r1 r2 in kr and min(r1, r2) in the cap; they agree for equal spheres. LIGGGHTS does not rotate the stored rolling moment with the contact; YADE and esys-rs keep it in the tangent plane.".to_string());
    }
    notes.push("Integrators: ESyS and esys-rs first-order symplectic Euler (v then x), LIGGGHTS velocity Verlet, YADE leapfrog; the shear spring kinematics also differ slightly (LIGGGHTS uses contact radii r - delta/2, YADE rotates the shear vector). Differences of order (omega dt)^2 are expected.".to_string());
    notes
}

/// A code's stored reference (`metrics.json`, `series.json`), or None when there is none.
fn load_stored(
    root: &Path,
    code: &str,
    case: &Case,
) -> Result<Option<(CodeSummary, PathBuf)>, String> {
    let rd = reference_dir(root, code, &case.name)?;
    let Ok(t) = case::read_small(&rd.join("metrics.json"), 64 << 20) else {
        return Ok(None);
    };
    inside_reference_data(root, &rd)?;
    let mut s: CodeSummary = serde_json::from_str(&t)
        .map_err(|e| format!("{}: {e}", rd.join("metrics.json").display()))?;
    s.full = case::read_small(&rd.join("series.json"), 256 << 20)
        .ok()
        .and_then(|t| serde_json::from_str(&t).ok())
        .unwrap_or_default();
    s.source = "stored".into();
    Ok(Some((s, rd)))
}

/// The run of one code: its stored reference (not installed, or `--stored`), a reused run, or a
/// new run in `out/<code>/`. None when the code is left out of the report.
fn run_one(
    code: &str,
    case: &Case,
    parts: &Particles,
    out: &Path,
    o: &Options,
    notes: &mut Vec<String>,
) -> Result<Option<CodeSummary>, String> {
    let peer = codes::peer(code, o.esys_rs_exe).ok_or_else(|| format!("unknown code '{code}'"))?;
    let why = if o.stored.iter().any(|c| c == code) {
        Some(format!(
            "{code}: --stored asks for its stored reference instead of a run"
        ))
    } else {
        peer.missing()
    };
    if let Some(why) = why {
        return Ok(match load_stored(o.repo_root, code, case)? {
            Some((s, rd)) => {
                notes.push(format!(
                    "{why}; using its stored reference outputs ({})",
                    rd.display()
                ));
                Some(s)
            }
            None => {
                notes.push(format!("{why}; it is left out of this report"));
                None
            }
        });
    }
    let r = match reused(peer.as_ref(), case, parts, o, notes)? {
        Some(r) => r,
        None => {
            if let Some(sig) = crate::interrupt::requested() {
                return Err(format!("stopped by {sig} before running {code}"));
            }
            eprintln!("compare: running {code} ...");
            let limit = o
                .time_limit_s
                .unwrap_or_else(|| case.time_limit_s(parts.list.len()));
            codes::run_code(peer.as_ref(), case, parts, &out.join(code), limit)?
        }
    };
    let m = measure(case, &r.frames).map_err(|e| format!("{code}: {e}"))?;
    let pts = r.n_particles as f64 * case.physics.nsteps as f64 / r.wall_s;
    Ok(Some(CodeSummary {
        version: r.version,
        command: r.command,
        wall_s: r.wall_s,
        particle_steps_per_s: pts,
        source: "run".into(),
        metrics: m.scalars.clone(),
        full: m,
    }))
}

/// The first complete earlier run of the code among the `--reuse` folders.
fn reused(
    peer: &dyn PeerCode,
    case: &Case,
    parts: &Particles,
    o: &Options,
    notes: &mut Vec<String>,
) -> Result<Option<RunResult>, String> {
    let code = peer.name();
    for d in o.reuse {
        if let Some(r) = codes::reuse(peer, case, parts, &d.join(code))? {
            notes.push(format!(
                "{code}: outputs reused from {}",
                d.join(code).display()
            ));
            return Ok(Some(r));
        }
    }
    Ok(None)
}

/// Refuse, before anything is written, a `--reuse` folder whose run of a case's code is marked
/// unfinished.
fn check_reuse(case: &Case, o: &Options) -> Result<(), String> {
    for d in o.reuse {
        for code in &case.codes {
            let dir = d.join(code);
            if dir.join("run.log").exists() {
                crate::output::status::require_complete(&dir)
                    .map_err(|e| format!("--reuse: {e}"))?;
            }
        }
    }
    Ok(())
}

/// Write a run as the code's stored reference.
fn store(
    root: &Path,
    code: &str,
    case: &Case,
    case_path: &Path,
    s: &CodeSummary,
) -> Result<(), String> {
    let rd = reference_dir(root, code, &case.name)?;
    std::fs::create_dir_all(&rd).map_err(|e| format!("{}: {e}", rd.display()))?;
    inside_reference_data(root, &rd)?;
    let write = |name: &str, text: String| {
        std::fs::write(rd.join(name), text).map_err(|e| format!("{}: {e}", rd.join(name).display()))
    };
    let js = serde_json::to_string_pretty(s).map_err(|e| e.to_string())?;
    write("metrics.json", js + "\n")?;
    write(
        "series.json",
        serde_json::to_string(&s.full).map_err(|e| e.to_string())?,
    )?;
    let md = report::md;
    let prov = format!(
        "# {code}, cross-checker case `{}`\n\n{}\n\nMade by `esys-rs compare {} --out DIR --store-reference` on {} with {code} {} (<code>{}</code>, {:.1} s).\nmetrics.json: the scalar metrics (and the run's version, command and timing); series.json: the time series the report overlays.\nRegenerate: `compare/store_references.sh`.\n",
        case.name,
        md(&case.description),
        md(&case_path.display().to_string()),
        chrono_like_now(),
        md(&s.version),
        md(&s.command),
        s.wall_s
    );
    write("PROVENANCE.md", prov)
}

/// Run a case; returns the summary (the report files are written to `out`). The case, its
/// particles, every input and the `--reuse` folders' status are checked before anything is
/// written; `out/<code>/` is made when the code runs, `out` itself at the latest for the report.
pub fn run_case(case_path: &Path, out: &Path, o: &Options) -> Result<Summary, String> {
    let (mut case, parts, _) = load_checked(case_path)?;
    select_codes(&mut case, case_path, o)?;
    check_reuse(&case, o)?;
    let mut notes = case_notes(&case);
    let mut results: BTreeMap<String, CodeSummary> = BTreeMap::new();
    for code in &case.codes {
        let Some(s) = run_one(code, &case, &parts, out, o, &mut notes)? else {
            continue;
        };
        if o.store_reference && s.source == "run" {
            store(o.repo_root, code, &case, case_path, &s)?;
        }
        results.insert(code.clone(), s);
    }
    let mut checks = cross_checks(&case, &results);
    checks.extend(analytic_checks(&case, &parts, &results, &mut notes));
    checks.extend(curve_checks(&case, &results));
    if !o.store_reference {
        checks.extend(reference_checks(&case, o.repo_root, &results, &mut notes));
    }
    let summary = Summary {
        case: case.name.to_string(),
        codes: results,
        checks,
        notes,
        description: case.description.clone(),
        kind: case.kind.clone(),
    };
    // made only now when no code ran: a refused stored or reused file leaves no folder behind
    std::fs::create_dir_all(out).map_err(|e| format!("{}: {e}", out.display()))?;
    report::write(&summary, out)?;
    Ok(summary)
}

/// ESyS-Particle has no rolling law: it runs without it when the case has one.
fn law_differs(case: &Case, code: &str) -> bool {
    code == "esys-particle" && case.rolling()
}

/// Each compared scalar between every two codes.
fn cross_checks(case: &Case, results: &BTreeMap<String, CodeSummary>) -> Vec<Check> {
    let mut checks = Vec::new();
    let names: Vec<&String> = results.keys().collect();
    for (metric, deft, rolling_sensitive) in compared(case) {
        let tol = case.tol(metric, deft);
        for (i, a) in names.iter().enumerate() {
            for b in names.iter().skip(i + 1) {
                if rolling_sensitive && (law_differs(case, a) || law_differs(case, b)) {
                    continue;
                }
                let get = |c: &str| results.get(c).and_then(|s| s.metrics.get(metric)).copied();
                if let (Some(x), Some(y)) = (get(a), get(b)) {
                    if !(x.is_finite() && y.is_finite()) {
                        continue;
                    }
                    let codes = vec![a.to_string(), b.to_string()];
                    checks.push(Check::new(metric.into(), codes, rel_err(x, y), tol));
                }
            }
        }
    }
    checks
}

/// Each code against the analytic solution of a pair case.
fn analytic_checks(
    case: &Case,
    parts: &Particles,
    results: &BTreeMap<String, CodeSummary>,
    notes: &mut Vec<String>,
) -> Vec<Check> {
    let mut checks = Vec::new();
    let Some((label, an)) = analytic(case, parts) else {
        return checks;
    };
    notes.push(format!(
        "{label}: {}",
        an.iter()
            .map(|(k, v)| format!("{k} = {v:.6e}"))
            .collect::<Vec<_>>()
            .join(", ")
    ));
    for (metric, want) in &an {
        let tol = case.tol(&format!("analytic_{metric}"), case.tol(metric, 1e-2));
        for (n, s) in results {
            if let Some(x) = s.metrics.get(metric) {
                checks.push(Check::new(
                    format!("{metric} vs analytic"),
                    vec![n.clone()],
                    rel_err(*x, *want),
                    tol,
                ));
            }
        }
    }
    checks
}

/// Each code's curves against esys-rs's.
fn curve_checks(case: &Case, results: &BTreeMap<String, CodeSummary>) -> Vec<Check> {
    let mut checks = Vec::new();
    let Some(base) = results.get("esys-rs") else {
        return checks;
    };
    let ctol = case.tol("curves", if case.kind == "column" { 0.1 } else { 0.05 });
    for (n, s) in results.iter().filter(|(n, _)| *n != "esys-rs") {
        if law_differs(case, n) {
            continue;
        }
        for (k, a) in &s.full.series {
            if k.starts_with("final profile") {
                continue;
            }
            if let Some((l2, _)) = base.full.series.get(k).and_then(|b| curve_l2(a, b)) {
                checks.push(Check::new(
                    format!("{k} (relative L2)"),
                    vec![n.clone(), "esys-rs".into()],
                    l2,
                    ctol,
                ));
            }
        }
    }
    checks
}

/// Each code that ran against its own stored outputs.
fn reference_checks(
    case: &Case,
    root: &Path,
    results: &BTreeMap<String, CodeSummary>,
    notes: &mut Vec<String>,
) -> Vec<Check> {
    let mut checks = Vec::new();
    let tol = case.tol("reference", 1e-6);
    for (n, s) in results.iter().filter(|(_, s)| s.source == "run") {
        let stored = match load_stored(root, n, case) {
            Ok(Some((r, _))) => r,
            Ok(None) => {
                let rd = reference_dir(root, n, &case.name).unwrap_or_default();
                notes.push(format!(
                    "{n}: no stored reference in {} (make one with --store-reference)",
                    rd.display()
                ));
                continue;
            }
            Err(e) => {
                notes.push(format!("{n}: the stored reference is unusable: {e}"));
                continue;
            }
        };
        for (k, v) in &s.metrics {
            if let Some(w) = stored.metrics.get(k) {
                if v.is_finite() && w.is_finite() {
                    checks.push(Check::new(
                        format!("{k} vs stored reference"),
                        vec![n.clone()],
                        rel_err(*v, *w),
                        tol,
                    ));
                }
            }
        }
    }
    checks
}

/// UTC date and time, without a date crate: from `date -u` when available.
fn chrono_like_now() -> String {
    std::process::Command::new("date")
        .args(["-u", "+%Y-%m-%d %H:%M UTC"])
        .output()
        .ok()
        .map(|o| String::from_utf8_lossy(&o.stdout).trim().to_string())
        .unwrap_or_else(|| "?".into())
}
