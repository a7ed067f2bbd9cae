//! The case description of the cross-checker (`CASE.toml`): which codes, the particles (a `.geo`
//! in ESyS's frame), the physics every code must reproduce, what to record, and per-metric
//! tolerances. Frames: the case frame is x run-out, y out-of-plane (periodic when `width > 0`),
//! z up; the `.geo` and ESyS use X' = y, Y' = z, Z' = x (ESyS allows only X' periodic).

use serde::Deserialize;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Case {
    pub name: String,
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

impl Case {
    pub fn load(path: &Path) -> Result<(Case, PathBuf), String> {
        let text = std::fs::read_to_string(path)
            .map_err(|e| format!("{}: cannot read: {e}", path.display()))?;
        let case: Case = toml::from_str(&text).map_err(|e| {
            let at = e
                .span()
                .map(|s| {
                    let line = text[..s.start].matches('\n').count() + 1;
                    let col = s.start - text[..s.start].rfind('\n').map_or(0, |k| k + 1) + 1;
                    format!("{line}:{col}")
                })
                .unwrap_or_else(|| "1:1".into());
            format!("{}:{at}: error: {}", path.display(), e.message())
        })?;
        for c in &case.codes {
            if !super::CODES.contains(&c.as_str()) {
                return Err(format!(
                    "{}: error: unknown code '{c}'; expected one of {}",
                    path.display(),
                    super::CODES.join(", ")
                ));
            }
        }
        if case.kind != "pair" && case.kind != "column" {
            return Err(format!(
                "{}: error: kind must be \"pair\" or \"column\", found \"{}\"",
                path.display(),
                case.kind
            ));
        }
        let dir = path
            .parent()
            .map(Path::to_path_buf)
            .filter(|p| !p.as_os_str().is_empty())
            .unwrap_or_else(|| ".".into());
        Ok((case, dir))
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
