//! The case description of the cross-checker (`CASE.toml`): which codes, the particles (a `.geo`
//! in ESyS's frame), the physics every code must reproduce, what to record, and per-metric
//! tolerances. Frames: the case frame is x run-out, y out-of-plane (periodic when `width > 0`),
//! z up; the `.geo` and ESyS use X' = y, Y' = z, Z' = x (ESyS allows only X' periodic).
//!
//! A case file is data from anyone (CI runs proposed cases): [`Case::load`] accepts it only when
//! every value is one the generated inputs can carry as data. The name is an identifier (it names
//! folders and appears in comments of generated code), every number is finite and within bounds
//! that keep the run's memory and the report's sizes small, and every error is located
//! (`file:line:col: error: ...`).

use serde::Deserialize;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// Longest case name.
pub const MAX_NAME: usize = 64;
/// Most output frames a case may ask for (each holds every particle).
pub const MAX_FRAMES: i64 = 100_000;
/// Most steps a case may ask for.
pub const MAX_STEPS: i64 = 1_000_000_000;
/// Largest magnitude of any number of a case (SI units): far beyond any granular case, small
/// enough that products of a few of them stay finite in the generated inputs.
pub const MAX_MAGNITUDE: f64 = 1e30;
/// Largest coordinate of the simulation box (m): the final profile has one bin per 2 mm.
pub const MAX_COORD: f64 = 1000.0;
/// Largest case file and `.geo` file read (bytes).
pub const MAX_CASE_BYTES: u64 = 1 << 20;
pub const MAX_GEO_BYTES: u64 = 256 << 20;

/// A case name: letters, digits, `_`, `.` and `-`, not starting with `.` or `-`, no `..`, at most
/// [`MAX_NAME`] characters. Only such a name reaches a path or a generated input.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(try_from = "String")]
pub struct CaseName(String);

impl CaseName {
    pub fn as_str(&self) -> &str {
        &self.0
    }
}

impl std::fmt::Display for CaseName {
    fn fmt(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

impl TryFrom<String> for CaseName {
    type Error = String;
    fn try_from(s: String) -> Result<CaseName, String> {
        check_identifier(&s, "case name")?;
        Ok(CaseName(s))
    }
}

/// `Ok` when `s` is an identifier in the sense of [`CaseName`]; the message names `what`.
pub fn check_identifier(s: &str, what: &str) -> Result<(), String> {
    const RULE: &str = "letters, digits, '_', '.' and '-', not starting with '.' or '-'";
    if s.is_empty() {
        return Err(format!("the {what} is empty; it must be {RULE}"));
    }
    if s.chars().count() > MAX_NAME {
        return Err(format!("the {what} is longer than {MAX_NAME} characters"));
    }
    if let Some(c) = s
        .chars()
        .find(|c| !(c.is_ascii_alphanumeric() || matches!(c, '_' | '.' | '-')))
    {
        return Err(format!("the {what} {s:?} holds {c:?}; it must be {RULE}"));
    }
    if s.starts_with('.') || s.starts_with('-') || s.contains("..") {
        return Err(format!(
            "the {what} {s:?} is not a plain name; it must be {RULE}, without '..'"
        ));
    }
    Ok(())
}

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Case {
    pub name: CaseName,
    #[serde(default)]
    pub description: String,
    /// `pair` (two-particle collisions: trajectories and the analytic solution) or `column`
    /// (granular flows: run-out, deposit, energies).
    pub kind: String,
    pub codes: Vec<String>,
    /// Particles (ESyS frame; tag 1 = fixed, tag 2 = mobile), relative to the case file.
    pub geo: String,
    pub physics: Physics,
    #[serde(default)]
    pub initial: Initial,
    #[serde(default)]
    pub tolerance: BTreeMap<String, f64>,
    /// The analytic solution a `pair` case is checked against.
    #[serde(default)]
    pub analytic: Option<String>,
    /// Column cases: Li (the back wall is at x = 0), the floor top (Ep reference).
    #[serde(default)]
    pub li: f64,
    #[serde(default)]
    pub floor_top: f64,
    /// Wall-clock limit of each code's run (s); default from the case's size
    /// ([`Case::time_limit_s`]).
    #[serde(default)]
    pub time_limit: Option<f64>,
    /// Where the case came from, for located errors after loading.
    #[serde(skip)]
    pub source: Source,
}

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Physics {
    /// Linear normal stiffness (N/m), shear stiffness ratio Ks/Kn, Coulomb friction.
    pub kn: f64,
    #[serde(default = "ks_ratio")]
    pub ks_ratio: f64,
    pub mu: f64,
    /// Rolling resistance (paper eqs. 3-4): kr = beta Ks r^2, M_max = eta r Fn.
    #[serde(default)]
    pub beta: f64,
    #[serde(default)]
    pub eta: f64,
    pub rho: f64,
    /// Gravity along -z (m/s^2).
    #[serde(default)]
    pub g: f64,
    pub dt: f64,
    pub nsteps: i64,
    /// Output interval (steps).
    pub every: i64,
    /// Periodic out-of-plane width (m); 0 = not periodic.
    #[serde(default)]
    pub width: f64,
    /// Frictionless walls of stiffness Kn: the back wall at x = 0 (normal +x), the safety plane at
    /// z = 0 (normal +z).
    #[serde(default)]
    pub back_wall: bool,
    #[serde(default)]
    pub floor_wall: bool,
    /// Simulation box in the case frame: [xmin, xmax, zmin, zmax] (y is [0, width] or the
    /// particles' extent).
    pub domain: [f64; 4],
}

fn ks_ratio() -> f64 {
    0.9
}

#[derive(Debug, Clone, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Initial {
    /// [id, vx, vy, vz] in the case frame.
    #[serde(default)]
    pub velocities: Vec<[f64; 4]>,
    /// [id, wx, wy, wz].
    #[serde(default)]
    pub spins: Vec<[f64; 4]>,
}

/// A case file's path and text: turns a key into `file:line:col`.
#[derive(Debug, Clone, Default)]
pub struct Source {
    pub path: PathBuf,
    pub text: String,
}

impl Source {
    /// `file:line:col: error: msg`, at the value of `key` in `[table]` (None: the top level), or
    /// at the table's header, or at 1:1 when the file does not spell the key out.
    pub fn error(&self, table: Option<&str>, key: &str, msg: &str) -> String {
        let (line, col) = self.locate(table, key).unwrap_or((1, 1));
        format!("{}:{line}:{col}: error: {msg}", self.path.display())
    }

    fn locate(&self, table: Option<&str>, key: &str) -> Option<(usize, usize)> {
        let mut current: Option<String> = None;
        let mut header = None;
        for (i, line) in self.text.lines().enumerate() {
            let t = line.trim_start();
            if let Some(h) = t.strip_prefix('[') {
                let name = h.split(']').next().unwrap_or("").trim().to_string();
                if Some(name.as_str()) == table {
                    header = Some((i + 1, line[..line.len() - t.len()].chars().count() + 1));
                }
                current = Some(name);
                continue;
            }
            if current.as_deref() != table {
                continue;
            }
            let Some(rest) = t.strip_prefix(key) else {
                continue;
            };
            let after = rest.trim_start();
            if let Some(v) = after.strip_prefix('=') {
                let value = v.trim_start();
                let col = line[..line.len() - value.len()].chars().count() + 1;
                return Some((i + 1, col));
            }
        }
        header
    }
}

impl Case {
    /// Read and validate a case file; returns the case and the folder its paths are relative to.
    pub fn load(path: &Path) -> Result<(Case, PathBuf), String> {
        let text = read_small(path, MAX_CASE_BYTES)?;
        let mut case: Case = toml::from_str(&text).map_err(|e| {
            let at = e.span().map(|s| line_col(&text, s.start)).unwrap_or((1, 1));
            format!(
                "{}:{}:{}: error: {}",
                path.display(),
                at.0,
                at.1,
                e.message().trim_end()
            )
        })?;
        case.source = Source {
            path: path.to_path_buf(),
            text,
        };
        case.validate()?;
        let dir = path
            .parent()
            .map(Path::to_path_buf)
            .filter(|p| !p.as_os_str().is_empty())
            .unwrap_or_else(|| ".".into());
        Ok((case, dir))
    }

    /// A located error at `key` of `[table]`.
    pub fn error(&self, table: Option<&str>, key: &str, msg: &str) -> String {
        self.source.error(table, key, msg)
    }

    fn validate(&self) -> Result<(), String> {
        self.validate_top()?;
        self.validate_physics()?;
        self.validate_initial()?;
        for (k, v) in &self.tolerance {
            if k.chars().count() > 200 {
                return Err(self.error(
                    Some("tolerance"),
                    "",
                    "a tolerance name is longer than 200 characters",
                ));
            }
            if !(v.is_finite() && *v >= 0.0) {
                return Err(self.error(
                    Some("tolerance"),
                    k,
                    &format!("tolerance {k:?} must be a finite number >= 0, found {v}"),
                ));
            }
        }
        Ok(())
    }

    fn validate_top(&self) -> Result<(), String> {
        let top = |key: &str, msg: String| Err(self.error(None, key, &msg));
        if self.kind != "pair" && self.kind != "column" {
            return top(
                "kind",
                format!("kind must be \"pair\" or \"column\", found {:?}", self.kind),
            );
        }
        if self.codes.is_empty() {
            return top("codes", "the case lists no codes".into());
        }
        for (i, c) in self.codes.iter().enumerate() {
            if !super::CODES.contains(&c.as_str()) {
                return top(
                    "codes",
                    format!(
                        "unknown code {c:?}; expected one of {}",
                        super::CODES.join(", ")
                    ),
                );
            }
            if self.codes[..i].contains(c) {
                return top("codes", format!("code {c:?} is listed twice"));
            }
        }
        if self.description.chars().count() > 10_000 {
            return top(
                "description",
                "the description is longer than 10000 characters".into(),
            );
        }
        let geo_ok = !self.geo.is_empty()
            && self.geo.len() <= 4096
            && !self.geo.chars().any(char::is_control)
            && self.geo.ends_with(".geo");
        if !geo_ok {
            return top(
                "geo",
                format!(
                    "geo must be the path of a .geo file (at most 4096 bytes, no control characters), found {:?}",
                    self.geo
                ),
            );
        }
        match self.analytic.as_deref() {
            None => {}
            Some("head_on") if self.kind == "pair" => {}
            Some(a) => {
                return top(
                    "analytic",
                    format!("analytic must be \"head_on\" (pair cases only), found {a:?}"),
                )
            }
        }
        let column = self.kind == "column";
        self.number(
            None,
            "li",
            self.li,
            if column { Bound::Positive } else { Bound::Any },
            MAX_COORD,
        )?;
        self.number(None, "floor_top", self.floor_top, Bound::Any, MAX_COORD)?;
        if let Some(t) = self.time_limit {
            self.number(None, "time_limit", t, Bound::Positive, 1e7)?;
        }
        Ok(())
    }

    fn validate_physics(&self) -> Result<(), String> {
        let ph = &self.physics;
        let column = self.kind == "column";
        use Bound::*;
        for (key, v, b) in [
            ("kn", ph.kn, Positive),
            ("ks_ratio", ph.ks_ratio, NonNegative),
            ("mu", ph.mu, NonNegative),
            ("beta", ph.beta, NonNegative),
            ("eta", ph.eta, NonNegative),
            ("rho", ph.rho, Positive),
            ("g", ph.g, if column { Positive } else { NonNegative }),
            ("dt", ph.dt, Positive),
            ("width", ph.width, NonNegative),
        ] {
            self.number(Some("physics"), key, v, b, MAX_MAGNITUDE)?;
        }
        let at = |key: &str, msg: String| Err(self.error(Some("physics"), key, &msg));
        if !(1..=MAX_STEPS).contains(&ph.nsteps) {
            return at(
                "nsteps",
                format!("nsteps must be 1 to {MAX_STEPS}, found {}", ph.nsteps),
            );
        }
        if !(1..=ph.nsteps).contains(&ph.every) {
            return at(
                "every",
                format!(
                    "every (the output interval) must be 1 to nsteps = {}, found {}",
                    ph.nsteps, ph.every
                ),
            );
        }
        if self.frames() > MAX_FRAMES {
            return at(
                "every",
                format!(
                    "nsteps / every asks for {} outputs, more than {MAX_FRAMES}",
                    self.frames()
                ),
            );
        }
        for v in ph.domain {
            self.number(Some("physics"), "domain", v, Any, MAX_COORD)?;
        }
        let [x0, x1, z0, z1] = ph.domain;
        if !(x0 < x1 && z0 < z1) || (column && x1 <= 0.0) {
            return at(
                "domain",
                format!("domain [xmin, xmax, zmin, zmax] must have xmin < xmax and zmin < zmax{}, found {:?}", if column { " and xmax > 0" } else { "" }, ph.domain),
            );
        }
        if ph.width > 2.0 * MAX_COORD {
            return at(
                "width",
                format!("width must be at most {} m", 2.0 * MAX_COORD),
            );
        }
        Ok(())
    }

    fn validate_initial(&self) -> Result<(), String> {
        for (key, list) in [
            ("velocities", &self.initial.velocities),
            ("spins", &self.initial.spins),
        ] {
            let mut seen = std::collections::BTreeSet::new();
            for row in list.iter() {
                let id = row[0];
                if !(id.is_finite() && id.fract() == 0.0 && (0.0..=9.0e15).contains(&id)) {
                    return Err(self.error(
                        Some("initial"),
                        key,
                        &format!("{key}: a particle id must be a whole number >= 0, found {id}"),
                    ));
                }
                if !seen.insert(id as i64) {
                    return Err(self.error(
                        Some("initial"),
                        key,
                        &format!("{key}: particle {} is given twice", id as i64),
                    ));
                }
                for v in &row[1..] {
                    self.number(Some("initial"), key, *v, Bound::Any, MAX_MAGNITUDE)?;
                }
            }
        }
        Ok(())
    }

    fn number(
        &self,
        table: Option<&str>,
        key: &str,
        v: f64,
        b: Bound,
        max: f64,
    ) -> Result<(), String> {
        let ok = v.is_finite()
            && v.abs() <= max
            && match b {
                Bound::Any => true,
                Bound::NonNegative => v >= 0.0,
                Bound::Positive => v > 0.0,
            };
        if ok {
            return Ok(());
        }
        let want = match b {
            Bound::Any => "a finite number",
            Bound::NonNegative => "a finite number >= 0",
            Bound::Positive => "a finite number > 0",
        };
        Err(self.error(
            table,
            key,
            &format!(
                "{key} must be {want} of magnitude at most {max:e}, found {}",
                show(v)
            ),
        ))
    }

    /// The number of output frames: steps 0, every, 2 every, ... up to nsteps.
    pub fn frames(&self) -> i64 {
        self.physics.nsteps / self.physics.every.max(1) + 1
    }

    /// The step of the last output.
    pub fn last_output_step(&self) -> i64 {
        let every = self.physics.every.max(1);
        self.physics.nsteps / every * every
    }

    /// Each code's time limit (s): the case's, or a minute plus 1e-4 s per particle-step (on
    /// column_tiny 67 min, about six times ESyS-Particle's 10 min there, the slowest code).
    pub fn time_limit_s(&self, n_particles: usize) -> f64 {
        self.time_limit.unwrap_or_else(|| {
            (60.0 + 1e-4 * n_particles as f64 * self.physics.nsteps as f64).min(1e7)
        })
    }

    pub fn tol(&self, metric: &str, default: f64) -> f64 {
        self.tolerance.get(metric).copied().unwrap_or(default)
    }

    pub fn ks(&self) -> f64 {
        self.physics.kn * self.physics.ks_ratio
    }

    pub fn rolling(&self) -> bool {
        self.physics.beta > 0.0 && self.physics.eta > 0.0
    }
}

#[derive(Clone, Copy)]
enum Bound {
    Any,
    NonNegative,
    Positive,
}

/// A number as a message shows it: plain when short, in exponent form when tiny or huge.
fn show(v: f64) -> String {
    if v != 0.0 && v.is_finite() && !(1e-3..1e6).contains(&v.abs()) {
        format!("{v:e}")
    } else {
        format!("{v}")
    }
}

/// 1-based line and column of byte offset `at` of `text` (clamped to the text, UTF-8 safe).
fn line_col(text: &str, at: usize) -> (usize, usize) {
    let mut at = at.min(text.len());
    while !text.is_char_boundary(at) {
        at -= 1;
    }
    let before = &text[..at];
    let line = before.matches('\n').count() + 1;
    let start = before.rfind('\n').map_or(0, |k| k + 1);
    (line, before[start..].chars().count() + 1)
}

/// A regular file's text, at most `max` bytes: never blocks on a FIFO or reads a device.
pub fn read_small(path: &Path, max: u64) -> Result<String, String> {
    let meta =
        std::fs::metadata(path).map_err(|e| format!("{}: cannot read: {e}", path.display()))?;
    if !meta.is_file() {
        return Err(format!(
            "{}: cannot read: not a regular file",
            path.display()
        ));
    }
    if meta.len() > max {
        return Err(format!(
            "{}: cannot read: larger than {max} bytes",
            path.display()
        ));
    }
    std::fs::read_to_string(path).map_err(|e| format!("{}: cannot read: {e}", path.display()))
}
