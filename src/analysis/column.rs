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

use super::laws;
pub use super::rundir::{
    profile_bins, EnergyRow, FluxRow, Grain, LayerRow, Run, Snapshot, MAX_PROFILE_BINS,
};
use super::svg::{Plot, Series};
use crate::error::{Error, Result};
use serde::Serialize;
use std::collections::HashMap;
use std::fmt::Write as _;
use std::io::Write as _;
use std::path::{Path, PathBuf};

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

/// Highest particle top above `base` per x-bin of width `bin` over [0, xmax); empty when the
/// bins are not a positive number of at most [`MAX_PROFILE_BINS`] (callers with input-derived
/// lengths check [`profile_bins`] first, to say so).
pub fn profile(grains: &[Grain], base: f64, bin: f64, xmax: f64) -> Vec<(f64, f64)> {
    let Some(n) = profile_bins(xmax, bin).filter(|&n| n > 0) else {
        return Vec::new();
    };
    let mut h = vec![0.0f64; n];
    for g in grains {
        if g.x >= 0.0 && g.x < xmax {
            // x/bin < n here; `as usize` saturates, and min keeps the last bin's edge inside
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
    ((b'A' + k.min(25) as u8) as char).to_string()
}

/// Every file an analysis may write in RUN_DIR/analysis.
const ALL_OUTPUTS: [&str; 21] = [
    "front.csv",
    "front.svg",
    "profiles.csv",
    "profiles.svg",
    "final_profile.csv",
    "final_profile.svg",
    "failure.csv",
    "failure.svg",
    "energy.csv",
    "energy.svg",
    "dissipation.svg",
    "momentum.csv",
    "momentum.svg",
    "flux_sections.csv",
    "flux.svg",
    "flow_height.svg",
    "flux_B_layers.csv",
    "layers_B.svg",
    "summary.json",
    "summary.md",
    "summary.html",
];

/// The files of one analysis, kept in memory until all are computed, then written together:
/// a failed analysis leaves RUN_DIR/analysis as it was.
#[derive(Default)]
struct Files(Vec<(&'static str, String)>);

impl Files {
    fn add(&mut self, name: &'static str, text: String) {
        self.0.push((name, text));
    }

    fn get(&self, name: &str) -> Option<&str> {
        self.0.iter().find(|f| f.0 == name).map(|f| f.1.as_str())
    }

    /// Write every file to `name.part` first, then rename them all into place; on an error remove
    /// what this call wrote (and the folder, if it made it).
    fn commit(&self, out: &Path) -> Result<()> {
        let made = match std::fs::create_dir(out) {
            Ok(()) => true,
            Err(e) if e.kind() == std::io::ErrorKind::AlreadyExists && out.is_dir() => false,
            Err(e) => return Err(Error::io(out, &e)),
        };
        let mut written: Vec<PathBuf> = Vec::new();
        let r = self.write_parts(out, &mut written).and_then(|parts| {
            for (part, name) in parts.iter().zip(&self.0) {
                let dest = out.join(name.0);
                std::fs::rename(part, &dest).map_err(|e| Error::io(&dest, &e))?;
                written.push(dest);
            }
            Ok(())
        });
        if r.is_ok() {
            self.remove_stale(out);
        }
        if r.is_err() {
            for p in &written {
                let _ = std::fs::remove_file(p);
            }
            if made {
                let _ = std::fs::remove_dir(out);
            }
        }
        r
    }

    /// Remove the outputs of an earlier analysis that this one did not write (energy plots
    /// from a run since re-run without its budget, say): they would not describe this run.
    fn remove_stale(&self, out: &Path) {
        for name in ALL_OUTPUTS {
            if self.get(name).is_none() {
                let _ = std::fs::remove_file(out.join(name));
            }
        }
    }

    fn write_parts(&self, out: &Path, written: &mut Vec<PathBuf>) -> Result<Vec<PathBuf>> {
        let mut parts = Vec::new();
        for (name, text) in &self.0 {
            let part = out.join(format!("{name}.part"));
            written.push(part.clone());
            std::fs::File::create(&part)
                .and_then(|mut f| {
                    f.write_all(text.as_bytes())?;
                    f.sync_all()
                })
                .map_err(|e| Error::io(&part, &e))?;
            parts.push(part);
        }
        Ok(parts)
    }
}

/// Analyse a run directory: CSVs, SVG plots, summary.{md,html,json} in `RUN_DIR/analysis`.
/// A run marked incomplete (`esys-rs.status`) is refused, and nothing is written unless the
/// whole analysis succeeds.
pub fn analyze(dir: &Path) -> Result<Summary> {
    crate::output::status::require_complete(dir).map_err(Error::msg)?;
    let run = Run::load(dir)?;
    let mut files = Files::default();
    let (lf, hf) = profiles(&run, &mut files);
    let failure_angle = failure_plane(&run, &mut files);
    let en = energies(&run, &mut files);
    let plateau = momentum(&run, &en, &mut files);
    let (peak_sec, peak_flux) = sections(&run, en.e0, &mut files);
    let a = run.hi / run.li;
    let (li, hi) = (run.li, run.hi);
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
        ediss_fraction: en.ediss_fraction,
        ediss_slip_fraction: en.split.0,
        ediss_rolling_fraction: en.split.1,
        ediss_damping_fraction: en.split.2,
        e_numerical_fraction: en.split.3,
        energy_closure_max_rel_error: en.closure_max,
        e0: en.e0,
        t_peak_ek: en.t_peak,
        ek_peak_fraction: en.ek_peak_frac,
        t_rest: en.t_rest,
        t_end: run.big_t(run.last().t),
        ek_rot_max_fraction: en.ekrot_max,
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
    summaries(&s, &mut files)?;
    files.commit(&dir.join("analysis"))?;
    Ok(s)
}

/// summary.json, summary.md and summary.html (with the plots inlined).
fn summaries(s: &Summary, files: &mut Files) -> Result<()> {
    // serde_json writes a non-finite f64 as null, so this fails only on a bug
    let json = serde_json::to_string_pretty(s)
        .map_err(|e| Error::msg(format!("cannot write the summary as JSON: {e}")))?;
    files.add("summary.json", json + "\n");
    let md = summary_md(s);
    files.add("summary.md", md);
    let mut html = String::from("<!DOCTYPE html><html><head><meta charset=\"utf-8\"><title>Column collapse</title><style>body{font-family:sans-serif;max-width:1320px;margin:auto} table{border-collapse:collapse} td,th{border:1px solid #ccc;padding:3px 8px} .plots svg{margin:4px}</style></head><body>");
    html.push_str(&md_table_html(s));
    html.push_str("<div class=\"plots\">");
    for f in [
        "profiles.svg",
        "final_profile.svg",
        "failure.svg",
        "front.svg",
        "energy.svg",
        "dissipation.svg",
        "momentum.svg",
        "flux.svg",
        "flow_height.svg",
        "layers_B.svg",
    ] {
        if let Some(svg) = files.get(f) {
            html.push_str(svg);
        }
    }
    html.push_str("</div></body></html>\n");
    files.add("summary.html", html);
    Ok(())
}

/// Front vs T (Fig. 9) and the free-surface profiles (Figs. 5-6); returns (Lf, Hf).
fn profiles(run: &Run, files: &mut Files) -> (f64, f64) {
    let (li, hi) = (run.li, run.hi);
    let last = run.last();
    let bin = 2.0 * run.r_max;
    let xmax = run.floor_length;
    let mut csv = String::from("T,x_front,runout_normalised\n");
    let mut fpts = Vec::new();
    for s in &run.snaps {
        let f = front(&s.grains, 0.99);
        let _ = writeln!(csv, "{:.4},{:.6e},{:.5}", run.big_t(s.t), f, (f - li) / li);
        fpts.push((run.big_t(s.t), (f - li) / li));
    }
    files.add("front.csv", csv);
    let mut p = Plot::new(
        "Front position (99 % mass)",
        "T = t / sqrt(Hi/g)",
        "(x_front - Li) / Li",
    );
    p.series.push(Series::line("esys-rs", fpts));
    files.add("front.svg", p.render());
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
    files.add("profiles.csv", csv);
    files.add("profiles.svg", pp.render());
    let mut csv = String::from("x,h,x_over_li,h_over_hi\n");
    for (x, h) in &fin {
        let _ = writeln!(csv, "{x:.6e},{h:.6e},{:.5},{:.5}", x / li, h / hi);
    }
    files.add("final_profile.csv", csv);
    let mut p = Plot::new("Final deposit (normalised)", "x / Li", "h / Hi");
    p.series.push(Series::line(
        "esys-rs",
        fin.iter().map(|(x, h)| (x / li, h / hi)).collect(),
    ));
    files.add("final_profile.svg", p.render());
    (lf, hf)
}

/// The snapshot nearest to T = `tt` (snaps is never empty).
fn near(run: &Run, tt: f64) -> &Snapshot {
    run.snaps
        .iter()
        .min_by(|a, b| {
            (run.big_t(a.t) - tt)
                .abs()
                .total_cmp(&(run.big_t(b.t) - tt).abs())
        })
        .unwrap_or_else(|| run.last())
}

/// Each grain's mean speed between snapshots `fs` and `fe` (its speed at `fs` if they coincide).
fn mean_speeds(fs: &Snapshot, fe: &Snapshot) -> Vec<f64> {
    let later: HashMap<i64, &Grain> = fe.grains.iter().map(|g| (g.id, g)).collect();
    if fe.step > fs.step && fe.t > fs.t {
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
    }
}

/// The failure plane (Fig. 7): the angle of the line fitted to the top of the static wedge.
fn failure_plane(run: &Run, files: &mut Files) -> Option<f64> {
    let (li, hi) = (run.li, run.hi);
    let bin = 2.0 * run.r_max;
    let vthr = 0.01 * (run.g * hi).sqrt();
    let (fs, fe) = (near(run, 1.0), near(run, 2.0));
    let mean_speed = mean_speeds(fs, fe);
    let moving = |k: usize| mean_speed.get(k).is_some_and(|&v| v > vthr);
    let mut bpts = Vec::new();
    // bounded by Run::load (li / bin <= MAX_PROFILE_BINS)
    let nb = (li / bin).floor() as usize;
    for b in 0..nb {
        let (x0, x1) = (b as f64 * bin, (b + 1) as f64 * bin);
        let inbin: Vec<(usize, &Grain)> = fs
            .grains
            .iter()
            .enumerate()
            .filter(|(_, g)| g.x >= x0 && g.x < x1)
            .collect();
        // the top of the static wedge in this column of the grid, if grains move above it
        let ztop = inbin
            .iter()
            .filter(|(k, _)| !moving(*k))
            .map(|(_, g)| g.z - run.floor_top)
            .fold(f64::NEG_INFINITY, f64::max);
        let above = inbin
            .iter()
            .any(|(k, g)| moving(*k) && g.z - run.floor_top > ztop);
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
    files.add("failure.csv", csv);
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
    files.add("failure.svg", p.render());
    failure_angle
}

/// What the energy budget gives the summary; `e0` is NaN and the rest `None` without a usable
/// budget (no energy.csv, as from ESyS-Particle, or E0 <= 0).
struct Energies {
    e0: f64,
    ediss_fraction: f64,
    split: (Option<f64>, Option<f64>, Option<f64>, Option<f64>),
    closure_max: Option<f64>,
    t_peak: Option<f64>,
    ek_peak_frac: Option<f64>,
    t_rest: Option<f64>,
    ekrot_max: Option<f64>,
}

/// Ep above the floor top (the paper's eq. 11 reference).
fn ep_above_floor(run: &Run, r: &EnergyRow) -> f64 {
    r.ep - run.mass * run.g * run.floor_top
}

/// The energy budget (Figs. 10-12), relative to E0 at the start of the collapse.
fn energies(run: &Run, files: &mut Files) -> Energies {
    let mut en = Energies {
        e0: f64::NAN,
        ediss_fraction: f64::NAN,
        split: (None, None, None, None),
        closure_max: None,
        t_peak: None,
        ek_peak_frac: None,
        t_rest: None,
        ekrot_max: None,
    };
    let (Some(r0), Some(lastr)) = (run.energy.first(), run.energy.last()) else {
        return en;
    };
    let e0 = ep_above_floor(run, r0) + r0.ek_trans + r0.ek_rot;
    en.e0 = e0;
    // a quantity relative to a non-positive E0 means nothing: leave it NaN / n.a.
    if !(e0 > 0.0 && e0.is_finite()) {
        return en;
    }
    let mut csv = String::from("T,Ep,Ek_trans,Ek_rot,D_slip,D_rolling,D_contact_damping,D_global_damping,E_numerical,E_diss,closure_rel_E0\n");
    let mut cols: Vec<Vec<(f64, f64)>> = vec![Vec::new(); 8];
    let mut cmax: f64 = 0.0;
    let mut ek_series = Vec::new();
    for r in &run.energy {
        let bt = run.step_t(r.step);
        let ep = ep_above_floor(run, r);
        let (ekt, ekr) = (r.ek_trans, r.ek_rot);
        let d = [
            r.d_slip - r0.d_slip,
            r.d_rolling - r0.d_rolling,
            r.d_contact_damping - r0.d_contact_damping,
            r.d_global_damping - r0.d_global_damping,
            r.e_numerical - r0.e_numerical,
        ];
        let ediss = e0 - ep - ekt - ekr;
        let cl = r.closure_rel * r.e0 / e0;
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
    en.closure_max = Some(cmax);
    files.add("energy.csv", csv);
    let names = ["Ep", "Ek translational", "Ek rotational", "E dissipated"];
    let mut p = Plot::new("Energy budget", "T = t / sqrt(Hi/g)", "E / E0");
    for (n, c) in names.iter().zip(&cols) {
        p.series.push(Series::line(*n, c.clone()));
    }
    files.add("energy.svg", p.render());
    let mut p = Plot::new("Dissipation by mechanism", "T = t / sqrt(Hi/g)", "E / E0");
    let mech = [
        "sliding",
        "rolling plasticity",
        "damping",
        "numerical (-E_num)",
    ];
    for (n, c) in mech.iter().zip(&cols[4..]) {
        p.series.push(Series::line(*n, c.clone()));
    }
    files.add("dissipation.svg", p.render());
    en.split = (
        Some((lastr.d_slip - r0.d_slip) / e0),
        Some((lastr.d_rolling - r0.d_rolling) / e0),
        Some(
            (lastr.d_contact_damping - r0.d_contact_damping + lastr.d_global_damping
                - r0.d_global_damping)
                / e0,
        ),
        Some((lastr.e_numerical - r0.e_numerical) / e0),
    );
    kinetic_peak(&ek_series, e0, &mut en);
    en.ediss_fraction = (e0 - ep_above_floor(run, lastr) - lastr.ek_trans - lastr.ek_rot) / e0;
    en
}

/// The peak of Ek, the time of rest after it and the largest rotational share of Ek, from the
/// series (T, Ek, Ek_rot).
fn kinetic_peak(ek_series: &[(f64, f64, f64)], e0: f64, en: &mut Energies) {
    let (ip, peak) =
        ek_series
            .iter()
            .enumerate()
            .fold((0, 0.0), |a, (i, e)| if e.1 > a.1 { (i, e.1) } else { a });
    if peak <= 0.0 {
        return;
    }
    en.t_peak = ek_series.get(ip).map(|e| e.0);
    en.ek_peak_frac = Some(peak / e0);
    // rest: from here on Ek stays below 1 % of its peak
    en.t_rest = ek_series[ip..]
        .iter()
        .rev()
        .take_while(|e| e.1 < 0.01 * peak)
        .last()
        .map(|e| e.0);
    en.ekrot_max = ek_series
        .iter()
        .filter(|e| e.1 > 0.01 * peak)
        .map(|e| e.2 / e.1)
        .fold(None, |a: Option<f64>, v| Some(a.map_or(v, |a| a.max(v))));
}

/// Linear momentum of the column (Figs. 13-14); returns the plateau of px^2/p^2.
fn momentum(run: &Run, en: &Energies, files: &mut Files) -> Option<f64> {
    let mut csv = String::from("T,px,py,pz,px2_share,pz2_share\n");
    let (mut shp, mut pxs) = (Vec::new(), Vec::new());
    let p0 = run.mass * (run.g * run.hi).sqrt();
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
    }
    files.add("momentum.csv", csv);
    let mut p = Plot::new(
        "Linear momentum",
        "T = t / sqrt(Hi/g)",
        "p_x / (M sqrt(g Hi)),  px^2/p^2",
    );
    p.series.push(Series::line("p_x / (M sqrt(g Hi))", pxs));
    p.series.push(Series::line("px^2 / p^2", shp.clone()));
    files.add("momentum.svg", p.render());
    en.t_peak.and_then(|tp| plateau(run, tp, &shp))
}

/// The median of px^2/p^2 from the Ek peak at `tp` to where Ek falls below 10 % of it.
fn plateau(run: &Run, tp: f64, shares: &[(f64, f64)]) -> Option<f64> {
    let ek = |r: &EnergyRow| r.ek_trans + r.ek_rot;
    let peak = run.energy.iter().map(ek).fold(0.0, f64::max);
    let t_end10 = run
        .energy
        .iter()
        .map(|r| (run.step_t(r.step), ek(r)))
        .find(|(t, e)| *t > tp && *e < 0.1 * peak)
        .map_or(run.big_t(run.last().t), |x| x.0);
    let mut v: Vec<f64> = shares
        .iter()
        .filter(|(t, s)| *t >= tp && *t <= t_end10 && s.is_finite())
        .map(|x| x.1)
        .collect();
    v.sort_by(|a, b| a.total_cmp(b));
    v.get(v.len() / 2).copied()
}

/// Fluxes through the sections (Figs. 17-19); returns the section of the peak KE flux and it.
fn sections(run: &Run, e0: f64, files: &mut Files) -> (Option<String>, Option<f64>) {
    if run.flux.is_empty() || !(run.flux_interval > 0.0 && e0 > 0.0 && e0.is_finite()) {
        return (None, None);
    }
    let (li, hi) = (run.li, run.hi);
    let dtn = run.flux_interval / run.tscale;
    let mg = run.mass * run.g;
    let mut csv = String::from("T,section,position_over_li,height_over_hi,P,Fx,Fz,mass_rate\n");
    // planes are < MAX_SECTIONS (checked by Run::load)
    let nsec = run.flux.iter().map(|r| r.plane + 1).max().unwrap_or(0);
    let mut pser = vec![Vec::new(); nsec];
    let mut hser = vec![Vec::new(); nsec];
    let mut best = (0usize, f64::NEG_INFINITY);
    for r in &run.flux {
        let k = r.plane;
        let bt = run.step_t(r.step);
        let pflux = (r.ek_trans + r.ek_rot) / e0 / dtn;
        // momentum columns are in the deck (ESyS) frame: run-out Z' = px, up Y' = pz
        let fx = r.pz / run.flux_interval / mg;
        let fz = r.py / run.flux_interval / mg;
        let mrate = r.mass / run.mass / dtn;
        let _ = writeln!(
            csv,
            "{bt:.4},{},{:.4},{:.5},{pflux:.6e},{fx:.6e},{fz:.6e},{mrate:.6e}",
            section_name(k),
            r.position / li,
            r.height / hi
        );
        pser[k].push((bt, pflux));
        hser[k].push((bt, r.height / hi));
        if pflux > best.1 {
            best = (k, pflux);
        }
    }
    files.add("flux_sections.csv", csv);
    let secs = run.meta["sections"].as_array().cloned().unwrap_or_default();
    let label = |k: usize| {
        format!(
            "{} (x = {:.2} Li)",
            section_name(k),
            secs.get(k).and_then(|v| v.as_f64()).unwrap_or(f64::NAN) / li
        )
    };
    let title = "Flux of kinetic energy through sections (eq. 13)";
    files.add("flux.svg", section_plot(title, "P", pser, &label));
    let title = "Flow height at the sections";
    files.add(
        "flow_height.svg",
        section_plot(title, "h / Hi", hser, &label),
    );
    layers_b(run, e0, dtn, files);
    if best.1 > 0.0 {
        (Some(section_name(best.0)), Some(best.1))
    } else {
        (None, None)
    }
}

/// One line per section against T.
fn section_plot(
    title: &str,
    ylabel: &str,
    series: Vec<Vec<(f64, f64)>>,
    label: &dyn Fn(usize) -> String,
) -> String {
    let mut p = Plot::new(title, "T = t / sqrt(Hi/g)", ylabel);
    for (k, s) in series.into_iter().enumerate() {
        p.series.push(Series::line(label(k), s));
    }
    p.render()
}

/// Depth profiles at section B (Fig. 19), at four times spread over the passage of the flow.
fn layers_b(run: &Run, e0: f64, dtn: f64, files: &mut Files) {
    let nl = run.n_layers as f64;
    let mg = run.mass * run.g;
    let mut csv = String::from("T,layer,z_mid_over_h,P,Fx,mass_rate\n");
    let mut rows_b: Vec<(f64, usize, f64)> = Vec::new();
    for r in run.layers.iter().filter(|r| r.plane == 1) {
        let bt = run.step_t(r.step);
        let l = r.layer;
        let pl = (r.ek_trans + r.ek_rot) / e0 / dtn;
        let fx = r.pz / run.flux_interval / mg;
        let mr = r.mass / run.mass / dtn;
        let _ = writeln!(
            csv,
            "{bt:.4},{l},{:.3},{pl:.6e},{fx:.6e},{mr:.6e}",
            (l as f64 + 0.5) / nl
        );
        rows_b.push((bt, l, pl));
    }
    files.add("flux_B_layers.csv", csv);
    let mut active: Vec<f64> = rows_b.iter().filter(|r| r.2 > 0.0).map(|r| r.0).collect();
    active.dedup();
    let mut p = Plot::new(
        "Section B: flux of kinetic energy over the flow depth",
        "P (per layer)",
        "z / h",
    );
    for q in [0.1, 0.35, 0.6, 0.85] {
        // q in [0, 1): the index lies in 0..len when there is any
        let Some(&t) = active.get((active.len().saturating_sub(1) as f64 * q) as usize) else {
            break;
        };
        let mut pts: Vec<(f64, f64)> = rows_b
            .iter()
            .filter(|r| r.0 == t)
            .map(|r| (r.2, (r.1 as f64 + 0.5) / nl))
            .collect();
        pts.sort_by(|a, b| a.1.total_cmp(&b.1));
        p.series.push(Series::line(format!("T = {t:.2}"), pts));
    }
    p.yrange = Some((0.0, 1.0));
    files.add("layers_B.svg", p.render());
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
