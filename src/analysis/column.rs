//! Column-collapse analysis (`esys-rs analyze RUN_DIR`): the seed paper's measurements from the
//! outputs of `esys_scripts/column_collapse/collapse.py` (run.json, the .geo, snap.N.dat velocity
//! snapshots, energy.csv, flux.csv, flux_layers.csv). Everything is in the case frame (x run-out,
//! y out-of-plane, z up), lengths normalised by Li or Hi and time by `T = t/sqrt(Hi/g)`.
//!
//! Definitions (paper §4 and ../shared/bench/CASE.md):
//! - front: the particle-centre x below which 99 % of the column mass lies (so the 1 % of grains
//!   that saltate ahead do not count); Lf = final front; run-out `(Lf - Li)/Li`;
//! - profile: highest particle top above the floor top in bins of 2 r_max; Hf = its maximum;
//!   Hi = highest particle top at the start of the collapse;
//! - energies relative to the start of the collapse: `E0 = Ep + Ek` then, with Ep measured from
//!   the floor top (the paper's eq. 11, `E0 = M g Hi/2` for a uniform column); dissipated
//!   `E_diss = E0 - Ep - Ek` and its split by mechanism from the engine's budget;
//! - failure plane (Fig. 7): grains are "moving" when their mean speed between T = 1 and T = 2
//!   exceeds 1 % of sqrt(g Hi) (an instantaneous speed also catches the slow compaction of the
//!   whole column in these small, soft runs); in x-bins across the initial column the top of the
//!   static wedge, where moving grains lie above it, is fitted by a least-squares line whose angle
//!   to the horizontal is the failure angle (Rankine: 45 + phi/2);
//! - momentum `p = sum m v` of the column grains; `px^2/p^2` (Figs. 13-14), its plateau = median
//!   over the snapshots between the peak of Ek and the time Ek falls below 10 % of its peak;
//! - sections A, B, ...: normalised flux of kinetic energy `P = (dE/E0)/(dt/sqrt(Hi/g))` (eq. 13)
//!   and of momentum `F = (dp/dt)/(M g)` (eq. 16) through each plane per sampling interval, the
//!   flow height there, and the same per layer of the flow depth at section B (Fig. 19);
//! - rest: the first T after the peak from which Ek stays below 1 % of its peak.

use super::laws;
use super::svg::{Plot, Series};
use crate::error::{Error, Result};
use crate::input::geo::read_geo;
use serde::Serialize;
use std::collections::HashMap;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

#[derive(Debug, Clone, Copy)]
pub struct Grain {
    pub id: i64,
    pub x: f64,
    pub y: f64,
    pub z: f64,
    pub v: [f64; 3],
    pub r: f64,
    pub m: f64,
}

pub struct Snapshot {
    pub step: i64,
    pub t: f64,
    pub grains: Vec<Grain>,
}

/// A run directory, loaded.
pub struct Run {
    pub dir: PathBuf,
    pub meta: serde_json::Value,
    pub li: f64,
    pub hi: f64,
    pub floor_top: f64,
    pub g: f64,
    pub dt: f64,
    pub t0: i64,
    pub tscale: f64,
    pub r_max: f64,
    pub mass: f64,
    pub n_particles: usize,
    pub snaps: Vec<Snapshot>,
    pub energy: Vec<HashMap<String, f64>>,
    pub flux: Vec<Vec<f64>>,
    pub layers: Vec<Vec<f64>>,
    pub flux_interval: f64,
}

fn bad(path: &Path, msg: impl Into<String>) -> Error {
    Error::Run {
        step: 0,
        msg: format!("{}: {}", path.display(), msg.into()),
    }
}

fn num(meta: &serde_json::Value, key: &str, path: &Path) -> Result<f64> {
    meta.get(key)
        .and_then(|v| v.as_f64())
        .ok_or_else(|| bad(path, format!("missing number '{key}'")))
}

/// Numeric CSV (lines starting with '#' are comments; the first other line is the header).
fn read_csv(path: &Path) -> Result<(Vec<String>, Vec<Vec<f64>>, String)> {
    let text = std::fs::read_to_string(path).map_err(|e| Error::io(path, &e))?;
    let mut comments = String::new();
    let mut header: Option<Vec<String>> = None;
    let mut rows = Vec::new();
    for (ln, line) in text.lines().enumerate() {
        if line.starts_with('#') {
            comments.push_str(line);
            comments.push('\n');
            continue;
        }
        if line.trim().is_empty() {
            continue;
        }
        match &header {
            None => header = Some(line.split(',').map(|s| s.trim().to_string()).collect()),
            Some(h) => {
                let vals: std::result::Result<Vec<f64>, _> =
                    line.split(',').map(|s| s.trim().parse::<f64>()).collect();
                let vals = vals.map_err(|_| {
                    bad(
                        path,
                        format!(
                            "line {}: expected {} numbers, found '{line}'",
                            ln + 1,
                            h.len()
                        ),
                    )
                })?;
                if vals.len() != h.len() {
                    return Err(bad(
                        path,
                        format!(
                            "line {}: expected {} columns, found {}",
                            ln + 1,
                            h.len(),
                            vals.len()
                        ),
                    ));
                }
                rows.push(vals);
            }
        }
    }
    Ok((header.unwrap_or_default(), rows, comments))
}

impl Run {
    pub fn load(dir: &Path) -> Result<Run> {
        let mpath = dir.join("run.json");
        let text = std::fs::read_to_string(&mpath).map_err(|e| Error::io(&mpath, &e))?;
        let meta: serde_json::Value =
            serde_json::from_str(&text).map_err(|e| bad(&mpath, format!("not valid JSON: {e}")))?;
        if meta.get("frame").and_then(|v| v.as_str()) != Some("esys") {
            return Err(bad(&mpath, "expected \"frame\": \"esys\""));
        }
        let li = num(&meta, "li", &mpath)?;
        let floor_top = num(&meta, "floor_top", &mpath)?;
        let g = num(&meta, "g", &mpath)?;
        let rho = num(&meta, "rho", &mpath)?;
        let dt = num(&meta, "dt", &mpath)?;
        let t0 = num(&meta, "collapse_step", &mpath)? as i64;
        let snap_incr = num(&meta, "snap_incr", &mpath)? as i64;
        let geo_name = meta
            .get("geo")
            .and_then(|v| v.as_str())
            .ok_or_else(|| bad(&mpath, "missing \"geo\""))?;
        let gpath = if Path::new(geo_name).is_absolute() {
            PathBuf::from(geo_name)
        } else {
            dir.join(geo_name)
        };
        let geo = read_geo(&gpath)?;
        let mut radius: HashMap<i64, f64> = HashMap::new();
        let mut mass = 0.0;
        let mut r_max: f64 = 0.0;
        for p in &geo.particles {
            radius.insert(p.id, p.radius);
            r_max = r_max.max(p.radius);
            if p.tag == 2 {
                mass += rho * 4.0 / 3.0 * std::f64::consts::PI * p.radius.powi(3);
            }
        }
        let mut snaps = Vec::new();
        for k in 0.. {
            let sp = dir.join(format!("snap.{k}.dat"));
            if !sp.exists() {
                break;
            }
            let text = std::fs::read_to_string(&sp).map_err(|e| Error::io(&sp, &e))?;
            let mut grains = Vec::new();
            for (ln, line) in text.lines().enumerate() {
                let v: Vec<f64> = line
                    .split_whitespace()
                    .map(|s| s.parse::<f64>())
                    .collect::<std::result::Result<_, _>>()
                    .map_err(|_| {
                        bad(
                            &sp,
                            format!("line {}: expected 'id x y z vx vy vz'", ln + 1),
                        )
                    })?;
                if v.len() != 7 {
                    return Err(bad(
                        &sp,
                        format!("line {}: expected 7 numbers, found {}", ln + 1, v.len()),
                    ));
                }
                let r = *radius.get(&(v[0] as i64)).ok_or_else(|| {
                    bad(
                        &sp,
                        format!(
                            "line {}: particle {} is not in {}",
                            ln + 1,
                            v[0],
                            gpath.display()
                        ),
                    )
                })?;
                // ESyS frame (X' periodic, Y' up, Z' run-out) -> case frame (x run-out, y, z up)
                grains.push(Grain {
                    id: v[0] as i64,
                    x: v[3],
                    y: v[1],
                    z: v[2],
                    v: [v[6], v[4], v[5]],
                    r,
                    m: rho * 4.0 / 3.0 * std::f64::consts::PI * r * r * r,
                });
            }
            let step = t0 + k * snap_incr;
            snaps.push(Snapshot {
                step,
                t: (step - t0) as f64 * dt,
                grains,
            });
        }
        if snaps.is_empty() {
            return Err(bad(dir, "no snap.N.dat snapshots: was the collapse run?"));
        }
        let hi = snaps[0]
            .grains
            .iter()
            .map(|g| g.z + g.r)
            .fold(0.0, f64::max)
            - floor_top;
        let energy = match read_csv(&dir.join("energy.csv")) {
            Ok((h, rows, _)) => rows
                .into_iter()
                .map(|r| h.iter().cloned().zip(r).collect())
                .filter(|m: &HashMap<String, f64>| m["step"] as i64 >= t0)
                .collect(),
            Err(_) => Vec::new(),
        };
        let (flux, flux_interval) = match read_csv(&dir.join("flux.csv")) {
            Ok((_, rows, c)) => {
                let iv = c
                    .split("interval_s=")
                    .nth(1)
                    .and_then(|s| s.trim().parse::<f64>().ok())
                    .unwrap_or(0.0);
                (rows, iv)
            }
            Err(_) => (Vec::new(), 0.0),
        };
        let layers = read_csv(&dir.join("flux_layers.csv"))
            .map(|x| x.1)
            .unwrap_or_default();
        Ok(Run {
            dir: dir.to_path_buf(),
            li,
            hi,
            floor_top,
            g,
            dt,
            t0,
            tscale: (hi / g).sqrt(),
            r_max,
            mass,
            n_particles: geo.particles.len(),
            snaps,
            energy,
            flux,
            layers,
            flux_interval,
            meta,
        })
    }

    pub fn big_t(&self, t: f64) -> f64 {
        t / self.tscale
    }
}

/// x below which `frac` of the mass lies.
pub fn front(grains: &[Grain], frac: f64) -> f64 {
    let mut v: Vec<(f64, f64)> = grains.iter().map(|g| (g.x, g.m)).collect();
    v.sort_by(|a, b| a.0.total_cmp(&b.0));
    let total: f64 = v.iter().map(|p| p.1).sum();
    let mut acc = 0.0;
    for (x, m) in &v {
        acc += m;
        if acc >= frac * total {
            return *x;
        }
    }
    v.last().map(|p| p.0).unwrap_or(0.0)
}

/// Highest particle top above `base` per x-bin of width `bin` over [0, xmax).
pub fn profile(grains: &[Grain], base: f64, bin: f64, xmax: f64) -> Vec<(f64, f64)> {
    let n = (xmax / bin).ceil() as usize;
    let mut h = vec![0.0f64; n];
    for g in grains {
        if g.x >= 0.0 && g.x < xmax {
            let k = ((g.x / bin) as usize).min(n - 1);
            h[k] = h[k].max(g.z + g.r - base);
        }
    }
    h.into_iter()
        .enumerate()
        .map(|(k, v)| ((k as f64 + 0.5) * bin, v))
        .collect()
}

/// Least-squares line `z = c + s x`; returns (c, s).
fn fit_line(pts: &[(f64, f64)]) -> Option<(f64, f64)> {
    let n = pts.len() as f64;
    if pts.len() < 3 {
        return None;
    }
    let (sx, sz) = pts.iter().fold((0.0, 0.0), |a, p| (a.0 + p.0, a.1 + p.1));
    let (mx, mz) = (sx / n, sz / n);
    let (mut sxx, mut sxz) = (0.0, 0.0);
    for p in pts {
        sxx += (p.0 - mx) * (p.0 - mx);
        sxz += (p.0 - mx) * (p.1 - mz);
    }
    if sxx <= 0.0 {
        return None;
    }
    let s = sxz / sxx;
    Some((mz - s * mx, s))
}

#[derive(Debug, Clone, Serialize)]
pub struct Summary {
    pub series: String,
    pub eta: f64,
    pub beta: f64,
    pub alpha: f64,
    pub aspect_ratio: f64,
    pub li: f64,
    pub hi: f64,
    pub n_particles: usize,
    pub lf: f64,
    pub hf: f64,
    pub runout_normalised: f64,
    pub height_normalised: f64,
    pub height_over_hi: f64,
    pub ediss_fraction: f64,
    pub ediss_slip_fraction: Option<f64>,
    pub ediss_rolling_fraction: Option<f64>,
    pub ediss_damping_fraction: Option<f64>,
    pub e_numerical_fraction: Option<f64>,
    pub energy_closure_max_rel_error: Option<f64>,
    pub e0: f64,
    pub t_peak_ek: Option<f64>,
    pub ek_peak_fraction: Option<f64>,
    pub t_rest: Option<f64>,
    pub t_end: f64,
    pub ek_rot_max_fraction: Option<f64>,
    pub px2_share_plateau: Option<f64>,
    pub failure_angle_deg: Option<f64>,
    pub peak_flux_section: Option<String>,
    pub peak_flux: Option<f64>,
    pub lube_runout: f64,
    pub lajeunesse_runout: f64,
    pub wall_s: Option<f64>,
}

fn section_name(k: usize) -> String {
    ((b'A' + (k as u8).min(25)) as char).to_string()
}

fn write(path: &Path, text: &str, out: &mut Vec<PathBuf>) -> Result<()> {
    std::fs::write(path, text).map_err(|e| Error::io(path, &e))?;
    out.push(path.to_path_buf());
    Ok(())
}

/// Analyse a run directory: CSVs, SVG plots, summary.{md,html,json} in `RUN_DIR/analysis`.
pub fn analyze(dir: &Path) -> Result<Summary> {
    let run = Run::load(dir)?;
    let out = dir.join("analysis");
    std::fs::create_dir_all(&out).map_err(|e| Error::io(&out, &e))?;
    let mut files = Vec::new();
    let (li, hi) = (run.li, run.hi);
    let e0_of = |row: &HashMap<String, f64>| {
        row["Ep"] - run.mass * run.g * run.floor_top + row["Ek_trans"] + row["Ek_rot"]
    };
    let last = run.snaps.last().expect("checked in load");
    let t_end = run.big_t(last.t);
    let bin = 2.0 * run.r_max;
    let xmax = run.meta["floor_length"].as_f64().unwrap_or(10.0 * li);

    // ---- front vs T (Fig. 9), profiles (Figs. 5-6) ----
    let mut csv = String::from("T,x_front,runout_normalised\n");
    let mut fpts = Vec::new();
    for s in &run.snaps {
        let f = front(&s.grains, 0.99);
        let _ = writeln!(csv, "{:.4},{:.6e},{:.5}", run.big_t(s.t), f, (f - li) / li);
        fpts.push((run.big_t(s.t), (f - li) / li));
    }
    write(&out.join("front.csv"), &csv, &mut files)?;
    let mut p = Plot::new(
        "Front position (99 % mass)",
        "T = t / sqrt(Hi/g)",
        "(x_front - Li) / Li",
    );
    p.series.push(Series::line("esys-rs", fpts));
    write(&out.join("front.svg"), &p.render(), &mut files)?;
    let lf = front(&last.grains, 0.99);
    let fin = profile(&last.grains, run.floor_top, bin, xmax);
    let hf = fin.iter().map(|p| p.1).fold(0.0, f64::max);
    let mut csv = String::from("T,x,h,x_over_li,h_over_hi\n");
    let mut pp = Plot::new("Free-surface profiles every 0.5 T", "x / Li", "h / Hi");
    let mut next_t = 0.0;
    for s in &run.snaps {
        let bt = run.big_t(s.t);
        if bt + 1e-6 < next_t && !std::ptr::eq(s, last) {
            continue;
        }
        next_t = bt + 0.5 - 1e-6;
        let pr = profile(&s.grains, run.floor_top, bin, xmax);
        for (x, h) in &pr {
            let _ = writeln!(csv, "{bt:.3},{x:.6e},{h:.6e},{:.5},{:.5}", x / li, h / hi);
        }
        pp.series.push(Series::line(
            format!("T = {bt:.1}"),
            pr.iter().map(|(x, h)| (x / li, h / hi)).collect(),
        ));
    }
    pp.series.truncate(10);
    write(&out.join("profiles.csv"), &csv, &mut files)?;
    write(&out.join("profiles.svg"), &pp.render(), &mut files)?;
    let mut csv = String::from("x,h,x_over_li,h_over_hi\n");
    for (x, h) in &fin {
        let _ = writeln!(csv, "{x:.6e},{h:.6e},{:.5},{:.5}", x / li, h / hi);
    }
    write(&out.join("final_profile.csv"), &csv, &mut files)?;
    let mut p = Plot::new("Final deposit (normalised)", "x / Li", "h / Hi");
    p.series.push(Series::line(
        "esys-rs",
        fin.iter().map(|(x, h)| (x / li, h / hi)).collect(),
    ));
    write(&out.join("final_profile.svg"), &p.render(), &mut files)?;

    // ---- failure plane (Fig. 7): mean speed over T in [1, 2] ----
    let vthr = 0.01 * (run.g * hi).sqrt();
    let near = |tt: f64| {
        run.snaps
            .iter()
            .min_by(|a, b| {
                (run.big_t(a.t) - tt)
                    .abs()
                    .total_cmp(&(run.big_t(b.t) - tt).abs())
            })
            .expect("non-empty")
    };
    let (fs, fe) = (near(1.0), near(2.0));
    let later: HashMap<i64, &Grain> = fe.grains.iter().map(|g| (g.id, g)).collect();
    let mean_speed: Vec<f64> = if fe.step > fs.step {
        let dtt = fe.t - fs.t;
        // a grain gone by then (left the domain) counts as moving
        fs.grains
            .iter()
            .map(|a| {
                later.get(&a.id).map_or(f64::INFINITY, |b| {
                    ((b.x - a.x).powi(2) + (b.y - a.y).powi(2) + (b.z - a.z).powi(2)).sqrt() / dtt
                })
            })
            .collect()
    } else {
        fs.grains
            .iter()
            .map(|g| (g.v[0] * g.v[0] + g.v[1] * g.v[1] + g.v[2] * g.v[2]).sqrt())
            .collect()
    };
    let moving = |k: usize| mean_speed[k] > vthr;
    let mut bpts = Vec::new();
    let nb = (li / bin).floor() as usize;
    for b in 0..nb {
        let (x0, x1) = (b as f64 * bin, (b + 1) as f64 * bin);
        let inbin: Vec<usize> = (0..fs.grains.len())
            .filter(|&k| fs.grains[k].x >= x0 && fs.grains[k].x < x1)
            .collect();
        // the top of the static wedge in this column of the grid, if grains move above it
        let ztop = inbin
            .iter()
            .filter(|&&k| !moving(k))
            .map(|&k| fs.grains[k].z - run.floor_top)
            .fold(f64::NEG_INFINITY, f64::max);
        let above = inbin
            .iter()
            .any(|&k| moving(k) && fs.grains[k].z - run.floor_top > ztop);
        if ztop.is_finite() && above && ztop > bin {
            bpts.push((0.5 * (x0 + x1), ztop));
        }
    }
    let failure_angle = fit_line(&bpts)
        .filter(|(_, s)| *s < 0.0)
        .map(|(_, s)| (-s).atan().to_degrees());
    let mut csv = String::from("x,z_boundary\n");
    for (x, z) in &bpts {
        let _ = writeln!(csv, "{x:.6e},{z:.6e}");
    }
    write(&out.join("failure.csv"), &csv, &mut files)?;
    let mut p = Plot::new(
        &format!(
            "Grains moving over T = {:.1}-{:.1} (mean speed > 1 % sqrt(g Hi))",
            run.big_t(fs.t),
            run.big_t(fe.t)
        ),
        "x / Li",
        "z / Hi",
    );
    let (mut mv, mut st): (Vec<&Grain>, Vec<&Grain>) = (Vec::new(), Vec::new());
    for (k, g) in fs.grains.iter().enumerate() {
        if moving(k) {
            mv.push(g)
        } else {
            st.push(g)
        }
    }
    let sc = |v: &[&Grain]| {
        v.iter()
            .map(|g| (g.x / li, (g.z - run.floor_top) / hi))
            .collect()
    };
    p.series.push(Series::scatter("static", sc(&st)));
    p.series.push(Series::scatter("moving", sc(&mv)));
    if let Some((c, s)) = fit_line(&bpts) {
        p.series.push(Series::line(
            format!("fit {:.1} deg", failure_angle.unwrap_or(f64::NAN)),
            vec![(0.0, c / hi), (1.0, (c + s * li) / hi)],
        ));
    }
    let rk = (45.0f64 + 15.0).to_radians().tan();
    p.series.push(Series::dashed(
        "Rankine 60 deg (phi = 30)",
        vec![(1.0, 0.0), (0.0, rk * li / hi)],
    ));
    p.xrange = Some((0.0, 3.0));
    p.yrange = Some((0.0, 1.1));
    write(&out.join("failure.svg"), &p.render(), &mut files)?;

    // ---- energies (Figs. 10-12) ----
    let mut ediss_split = (None, None, None, None);
    let mut closure_max = None;
    let (mut t_peak, mut ek_peak_frac, mut t_rest, mut ekrot_max) = (None, None, None, None);
    let mut e0 = 0.0;
    if let Some(r0) = run.energy.first() {
        e0 = e0_of(r0);
        let base = |k: &str| r0[k];
        let mut csv = String::from("T,Ep,Ek_trans,Ek_rot,D_slip,D_rolling,D_contact_damping,D_global_damping,E_numerical,E_diss,closure_rel_E0\n");
        let mut cols: Vec<Vec<(f64, f64)>> = vec![Vec::new(); 8];
        let mut cmax: f64 = 0.0;
        let mut ek_series = Vec::new();
        for r in &run.energy {
            let bt = run.big_t((r["step"] - run.t0 as f64) * run.dt);
            let ep = r["Ep"] - run.mass * run.g * run.floor_top;
            let (ekt, ekr) = (r["Ek_trans"], r["Ek_rot"]);
            let d = [
                r["D_slip"] - base("D_slip"),
                r["D_rolling"] - base("D_rolling"),
                r["D_contact_damping"] - base("D_contact_damping"),
                r["D_global_damping"] - base("D_global_damping"),
                r["E_numerical"] - base("E_numerical"),
            ];
            let ediss = e0 - ep - ekt - ekr;
            let cl = r["closure_rel"] * r["E0"] / e0;
            cmax = cmax.max(cl.abs());
            let _ = writeln!(
                csv,
                "{bt:.4},{:.6e},{:.6e},{:.6e},{:.6e},{:.6e},{:.6e},{:.6e},{:.6e},{:.6e},{cl:.3e}",
                ep / e0,
                ekt / e0,
                ekr / e0,
                d[0] / e0,
                d[1] / e0,
                d[2] / e0,
                d[3] / e0,
                d[4] / e0,
                ediss / e0
            );
            for (k, v) in [ep, ekt, ekr, ediss, d[0], d[1], d[2] + d[3], -d[4]]
                .iter()
                .enumerate()
            {
                cols[k].push((bt, v / e0));
            }
            ek_series.push((bt, ekt + ekr, ekr));
        }
        closure_max = Some(cmax);
        write(&out.join("energy.csv"), &csv, &mut files)?;
        let names = ["Ep", "Ek translational", "Ek rotational", "E dissipated"];
        let mut p = Plot::new("Energy budget", "T = t / sqrt(Hi/g)", "E / E0");
        for (k, n) in names.iter().enumerate() {
            p.series.push(Series::line(*n, cols[k].clone()));
        }
        write(&out.join("energy.svg"), &p.render(), &mut files)?;
        let mut p = Plot::new("Dissipation by mechanism", "T = t / sqrt(Hi/g)", "E / E0");
        for (k, n) in [
            "sliding",
            "rolling plasticity",
            "damping",
            "numerical (-E_num)",
        ]
        .iter()
        .enumerate()
        {
            p.series.push(Series::line(*n, cols[4 + k].clone()));
        }
        write(&out.join("dissipation.svg"), &p.render(), &mut files)?;
        let lastr = run.energy.last().expect("non-empty");
        let fr = |k: &str| Some((lastr[k] - base(k)) / e0);
        ediss_split = (
            fr("D_slip"),
            fr("D_rolling"),
            Some(
                (lastr["D_contact_damping"] - base("D_contact_damping")
                    + lastr["D_global_damping"]
                    - base("D_global_damping"))
                    / e0,
            ),
            fr("E_numerical"),
        );
        let (ip, peak) =
            ek_series
                .iter()
                .enumerate()
                .fold((0, 0.0), |a, (i, e)| if e.1 > a.1 { (i, e.1) } else { a });
        if peak > 0.0 {
            t_peak = Some(ek_series[ip].0);
            ek_peak_frac = Some(peak / e0);
            // rest: from here on Ek stays below 1 % of its peak
            let mut rest = None;
            for i in (ip..ek_series.len()).rev() {
                if ek_series[i].1 >= 0.01 * peak {
                    break;
                }
                rest = Some(ek_series[i].0);
            }
            t_rest = rest;
            ekrot_max = ek_series
                .iter()
                .filter(|e| e.1 > 0.01 * peak)
                .map(|e| e.2 / e.1)
                .fold(None, |a: Option<f64>, v| Some(a.map_or(v, |a| a.max(v))));
        }
    }
    let ediss_fraction = match run.snaps.first() {
        _ if e0 > 0.0 => {
            let r = run.energy.last().expect("e0 > 0 needs rows");
            (e0 - (r["Ep"] - run.mass * run.g * run.floor_top) - r["Ek_trans"] - r["Ek_rot"]) / e0
        }
        _ => f64::NAN,
    };

    // ---- momentum (Figs. 13-14) ----
    let mut csv = String::from("T,px,py,pz,px2_share,pz2_share\n");
    let (mut shp, mut pxs) = (Vec::new(), Vec::new());
    let mut shares = Vec::new();
    let p0 = run.mass * (run.g * hi).sqrt();
    for s in &run.snaps {
        let mut pv = [0.0f64; 3];
        for g in &s.grains {
            for (p, v) in pv.iter_mut().zip(g.v) {
                *p += g.m * v;
            }
        }
        let p2 = pv[0] * pv[0] + pv[1] * pv[1] + pv[2] * pv[2];
        let bt = run.big_t(s.t);
        let (sx, sz) = if p2 > 0.0 {
            (pv[0] * pv[0] / p2, pv[2] * pv[2] / p2)
        } else {
            (f64::NAN, f64::NAN)
        };
        let _ = writeln!(
            csv,
            "{bt:.4},{:.6e},{:.6e},{:.6e},{sx:.5},{sz:.5}",
            pv[0], pv[1], pv[2]
        );
        shp.push((bt, sx));
        pxs.push((bt, pv[0] / p0));
        shares.push((bt, sx));
    }
    write(&out.join("momentum.csv"), &csv, &mut files)?;
    let mut p = Plot::new(
        "Linear momentum",
        "T = t / sqrt(Hi/g)",
        "p_x / (M sqrt(g Hi)),  px^2/p^2",
    );
    p.series.push(Series::line("p_x / (M sqrt(g Hi))", pxs));
    p.series.push(Series::line("px^2 / p^2", shp));
    write(&out.join("momentum.svg"), &p.render(), &mut files)?;
    // plateau window: from the Ek peak to where Ek falls below 10 % of it
    let plateau = t_peak.and_then(|tp| {
        let peak = run
            .energy
            .iter()
            .map(|r| r["Ek_trans"] + r["Ek_rot"])
            .fold(0.0, f64::max);
        let t_end10 = run
            .energy
            .iter()
            .map(|r| {
                (
                    run.big_t((r["step"] - run.t0 as f64) * run.dt),
                    r["Ek_trans"] + r["Ek_rot"],
                )
            })
            .find(|(t, e)| *t > tp && *e < 0.1 * peak)
            .map(|x| x.0)
            .unwrap_or(t_end);
        let mut v: Vec<f64> = shares
            .iter()
            .filter(|(t, s)| *t >= tp && *t <= t_end10 && s.is_finite())
            .map(|x| x.1)
            .collect();
        if v.is_empty() {
            return None;
        }
        v.sort_by(|a, b| a.total_cmp(b));
        Some(v[v.len() / 2])
    });

    // ---- sections (Figs. 17-19) ----
    let (mut peak_sec, mut peak_flux) = (None, None);
    if !run.flux.is_empty() && run.flux_interval > 0.0 && e0 > 0.0 {
        let dtn = run.flux_interval / run.tscale;
        let mg = run.mass * run.g;
        let mut csv = String::from("T,section,position_over_li,height_over_hi,P,Fx,Fz,mass_rate\n");
        let nsec = run
            .flux
            .iter()
            .map(|r| r[1] as usize + 1)
            .max()
            .unwrap_or(0);
        let mut pser = vec![Vec::new(); nsec];
        let mut hser = vec![Vec::new(); nsec];
        let mut best = (0usize, f64::NEG_INFINITY);
        for r in &run.flux {
            let k = r[1] as usize;
            let bt = run.big_t((r[0] - run.t0 as f64) * run.dt);
            let pflux = (r[6] + r[7]) / e0 / dtn;
            // momentum columns are in the deck (ESyS) frame: run-out Z' = px, up Y' = pz
            let fx = r[10] / run.flux_interval / mg;
            let fz = r[9] / run.flux_interval / mg;
            let mrate = r[5] / run.mass / dtn;
            let _ = writeln!(
                csv,
                "{bt:.4},{},{:.4},{:.5},{pflux:.6e},{fx:.6e},{fz:.6e},{mrate:.6e}",
                section_name(k),
                r[2] / li,
                r[3] / hi
            );
            pser[k].push((bt, pflux));
            hser[k].push((bt, r[3] / hi));
            if pflux > best.1 {
                best = (k, pflux);
            }
        }
        if best.1 > 0.0 {
            peak_sec = Some(section_name(best.0));
            peak_flux = Some(best.1);
        }
        write(&out.join("flux_sections.csv"), &csv, &mut files)?;
        let secs = run.meta["sections"].as_array().cloned().unwrap_or_default();
        let label = |k: usize| {
            format!(
                "{} (x = {:.2} Li)",
                section_name(k),
                secs.get(k).and_then(|v| v.as_f64()).unwrap_or(f64::NAN) / li
            )
        };
        let mut p = Plot::new(
            "Flux of kinetic energy through sections (eq. 13)",
            "T = t / sqrt(Hi/g)",
            "P",
        );
        for (k, s) in pser.into_iter().enumerate() {
            p.series.push(Series::line(label(k), s));
        }
        write(&out.join("flux.svg"), &p.render(), &mut files)?;
        let mut p = Plot::new(
            "Flow height at the sections",
            "T = t / sqrt(Hi/g)",
            "h / Hi",
        );
        for (k, s) in hser.into_iter().enumerate() {
            p.series.push(Series::line(label(k), s));
        }
        write(&out.join("flow_height.svg"), &p.render(), &mut files)?;
        // depth profiles at section B (Fig. 19)
        let nl = run.meta["layers"].as_f64().unwrap_or(5.0) as usize;
        let mut csv = String::from("T,layer,z_mid_over_h,P,Fx,mass_rate\n");
        let mut rows_b: Vec<(f64, usize, f64, f64, f64)> = Vec::new();
        for r in run.layers.iter().filter(|r| r[1] as usize == 1) {
            let bt = run.big_t((r[0] - run.t0 as f64) * run.dt);
            let l = r[2] as usize;
            let pl = (r[7] + r[8]) / e0 / dtn;
            let fx = r[11] / run.flux_interval / mg;
            let mr = r[6] / run.mass / dtn;
            let _ = writeln!(
                csv,
                "{bt:.4},{l},{:.3},{pl:.6e},{fx:.6e},{mr:.6e}",
                (l as f64 + 0.5) / nl as f64
            );
            rows_b.push((bt, l, pl, fx, mr));
        }
        write(&out.join("flux_B_layers.csv"), &csv, &mut files)?;
        // profiles at four times spread over the passage of the flow
        let active: Vec<f64> = {
            let mut ts: Vec<f64> = rows_b.iter().filter(|r| r.2 > 0.0).map(|r| r.0).collect();
            ts.dedup();
            ts
        };
        let mut p = Plot::new(
            "Section B: flux of kinetic energy over the flow depth",
            "P (per layer)",
            "z / h",
        );
        if !active.is_empty() {
            for q in [0.1, 0.35, 0.6, 0.85] {
                let t = active[((active.len() - 1) as f64 * q) as usize];
                let mut pts: Vec<(f64, f64)> = rows_b
                    .iter()
                    .filter(|r| r.0 == t)
                    .map(|r| (r.2, (r.1 as f64 + 0.5) / nl as f64))
                    .collect();
                pts.sort_by(|a, b| a.1.total_cmp(&b.1));
                p.series.push(Series::line(format!("T = {t:.2}"), pts));
            }
        }
        p.yrange = Some((0.0, 1.0));
        write(&out.join("layers_B.svg"), &p.render(), &mut files)?;
    }

    let a = hi / li;
    let s = Summary {
        series: run.meta["series"].as_str().unwrap_or("").to_string(),
        eta: run.meta["eta"].as_f64().unwrap_or(f64::NAN),
        beta: run.meta["beta"].as_f64().unwrap_or(f64::NAN),
        alpha: run.meta["alpha"].as_f64().unwrap_or(f64::NAN),
        aspect_ratio: a,
        li,
        hi,
        n_particles: run.n_particles,
        lf,
        hf,
        runout_normalised: (lf - li) / li,
        height_normalised: hf / li,
        height_over_hi: hf / hi,
        ediss_fraction,
        ediss_slip_fraction: ediss_split.0,
        ediss_rolling_fraction: ediss_split.1,
        ediss_damping_fraction: ediss_split.2,
        e_numerical_fraction: ediss_split.3,
        energy_closure_max_rel_error: closure_max,
        e0,
        t_peak_ek: t_peak,
        ek_peak_fraction: ek_peak_frac,
        t_rest,
        t_end,
        ek_rot_max_fraction: ekrot_max,
        px2_share_plateau: plateau,
        failure_angle_deg: failure_angle,
        peak_flux_section: peak_sec,
        peak_flux,
        lube_runout: laws::lube_runout(a),
        lajeunesse_runout: laws::lajeunesse_runout(a),
        wall_s: std::fs::read_to_string(dir.join("wall_s.txt"))
            .ok()
            .and_then(|s| s.trim().parse().ok()),
    };
    let json = serde_json::to_string_pretty(&s).expect("plain data");
    write(&out.join("summary.json"), &(json + "\n"), &mut files)?;
    let md = summary_md(&s);
    write(&out.join("summary.md"), &md, &mut files)?;
    let mut html = String::from("<!DOCTYPE html><html><head><meta charset=\"utf-8\"><title>Column collapse</title><style>body{font-family:sans-serif;max-width:1320px;margin:auto} table{border-collapse:collapse} td,th{border:1px solid #ccc;padding:3px 8px} .plots svg{margin:4px}</style></head><body>");
    html.push_str(&md_table_html(&s));
    html.push_str("<div class=\"plots\">");
    for f in [
        "profiles",
        "final_profile",
        "failure",
        "front",
        "energy",
        "dissipation",
        "momentum",
        "flux",
        "flow_height",
        "layers_B",
    ] {
        if let Ok(svg) = std::fs::read_to_string(out.join(format!("{f}.svg"))) {
            html.push_str(&svg);
        }
    }
    html.push_str("</div></body></html>\n");
    write(&out.join("summary.html"), &html, &mut files)?;
    Ok(s)
}

fn opt(v: Option<f64>, d: usize) -> String {
    v.map_or("n/a".into(), |x| format!("{x:.d$}"))
}

fn rows(s: &Summary) -> Vec<(&'static str, String)> {
    vec![
        (
            "series / beta / eta / alpha",
            format!(
                "{} / {} / {} / {}",
                if s.series.is_empty() { "-" } else { &s.series },
                s.beta,
                s.eta,
                s.alpha
            ),
        ),
        ("particles (floor + column)", s.n_particles.to_string()),
        (
            "Li, Hi (m); aspect ratio a = Hi/Li",
            format!("{:.4}, {:.4}; {:.3}", s.li, s.hi, s.aspect_ratio),
        ),
        ("run-out Lf (99 % mass front)", format!("{:.4} m", s.lf)),
        (
            "(Lf - Li)/Li",
            format!(
                "{:.3}  (Lube {:.2}, Lajeunesse {:.2}; band [{:.2}, {:.2}])",
                s.runout_normalised,
                s.lube_runout,
                s.lajeunesse_runout,
                0.8 * s.lube_runout,
                1.2 * s.lajeunesse_runout
            ),
        ),
        (
            "Hf/Li (Hf/Hi)",
            format!(
                "{:.3} ({:.3}); Lube {:.2}, Lajeunesse {:.2}",
                s.height_normalised,
                s.height_over_hi,
                laws::lube_height(s.aspect_ratio),
                laws::lajeunesse_height(s.aspect_ratio)
            ),
        ),
        (
            "E0 = Ep above the floor + Ek at the start",
            format!("{:.4e} J", s.e0),
        ),
        (
            "E_diss/E0 = 1 - (Ep + Ek)/E0 at the end",
            format!("{:.4}", s.ediss_fraction),
        ),
        (
            "  by sliding / rolling / damping",
            format!(
                "{} / {} / {}",
                opt(s.ediss_slip_fraction, 4),
                opt(s.ediss_rolling_fraction, 4),
                opt(s.ediss_damping_fraction, 4)
            ),
        ),
        (
            "  numerical energy error E_num/E0",
            opt(s.e_numerical_fraction, 5),
        ),
        (
            "energy budget closure, max |error|/E0",
            s.energy_closure_max_rel_error
                .map_or("n/a".into(), |x| format!("{x:.2e}")),
        ),
        (
            "T of peak Ek (Ek_max/E0)",
            format!("{} ({})", opt(s.t_peak_ek, 2), opt(s.ek_peak_fraction, 3)),
        ),
        (
            "T at rest (Ek < 1 % of peak); end of run",
            format!("{}; {:.2}", opt(s.t_rest, 2), s.t_end),
        ),
        ("max Ek_rot/Ek", opt(s.ek_rot_max_fraction, 3)),
        ("px^2/p^2 plateau", opt(s.px2_share_plateau, 3)),
        (
            "failure plane angle (Rankine 45 + phi/2 = 60)",
            s.failure_angle_deg
                .map_or("n/a".into(), |x| format!("{x:.1} deg")),
        ),
        (
            "section of peak KE flux (P)",
            format!(
                "{} ({})",
                s.peak_flux_section.clone().unwrap_or("n/a".into()),
                opt(s.peak_flux, 4)
            ),
        ),
        (
            "wall time",
            s.wall_s.map_or("n/a".into(), |x| format!("{x:.1} s")),
        ),
    ]
}

fn summary_md(s: &Summary) -> String {
    let mut m = String::from("# Column collapse: summary\n\n| quantity | value |\n|---|---|\n");
    for (k, v) in rows(s) {
        let _ = writeln!(m, "| {k} | {v} |");
    }
    m.push_str("\nPlots: profiles.svg (Fig. 5), final_profile.svg (Fig. 6), failure.svg (Fig. 7), front.svg (Fig. 9), energy.svg and dissipation.svg (Figs. 10-12), momentum.svg (Figs. 13-14), flux.svg and flow_height.svg (Figs. 17-18), layers_B.svg (Fig. 19); the numbers behind each are in the CSV of the same name.\n");
    m
}

fn md_table_html(s: &Summary) -> String {
    let mut h = String::from(
        "<h1>Column collapse: summary</h1><table><tr><th>quantity</th><th>value</th></tr>",
    );
    for (k, v) in rows(s) {
        let _ = write!(
            h,
            "<tr><td>{k}</td><td>{}</td></tr>",
            v.replace('<', "&lt;")
        );
    }
    h.push_str("</table>");
    h
}
