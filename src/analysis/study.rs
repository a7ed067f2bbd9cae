//! The paper's parametric study (`esys-rs study`): series T1 (beta = 1, eta = 0.1), T2 (no
//! rolling resistance) and T3 (T1 with 100x softer contacts, the paper's larger epsilon) over a
//! list of aspect ratios. For each a it packs a column of fixed area (`esys-rs pack-column`),
//! runs `collapse.py` (settling behind the gate with the T1 law for every series, so the series
//! start from the same kind of packing; then the collapse), analyses the run and collects the
//! summaries; then draws Fig. 8 (run-out and height vs a with the experimental laws) and Fig. 11
//! (dissipated fraction vs a). Runs go `jobs` at a time, each on one thread.

use super::column::{analyze, Summary};
use super::laws;
use super::svg::{Plot, Series};
use crate::error::{Error, Result};
use crate::input::geo::write_geo;
use crate::input::pack::{column, ColumnSpec};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

#[derive(Debug, Clone)]
pub struct StudySpec {
    pub series: Vec<String>,
    pub aspect_ratios: Vec<f64>,
    /// Column area Li*Hi (m^2) and out-of-plane width (m).
    pub area: f64,
    pub width: f64,
    pub r_min: f64,
    pub r_max: f64,
    pub kn: f64,
    pub dt: f64,
    pub settle_t: f64,
    pub run_t: f64,
    pub seed: u64,
    pub jobs: usize,
    /// The esys-rs binary that runs the decks (default: this one).
    pub exe: Option<PathBuf>,
}

impl StudySpec {
    /// `quick`: T1 and T2 at the paper's four a, ~600-grain columns (about 10 minutes on 2 cores);
    /// `paper`: T1, T2, T3 with 4x the area and twice the width (about 8x the particles).
    pub fn preset(name: &str) -> Option<StudySpec> {
        let quick = StudySpec {
            series: vec!["T1".into(), "T2".into()],
            aspect_ratios: vec![0.93, 3.26, 5.91, 9.27],
            area: 4.0e-4,
            width: 5.0e-3,
            r_min: 0.5e-3,
            r_max: 1.0e-3,
            kn: 6.0e3,
            dt: 1.5e-6,
            settle_t: 3.0,
            run_t: 8.0,
            seed: 2015,
            jobs: 2,
            exe: None,
        };
        match name {
            "quick" => Some(quick),
            "paper" => Some(StudySpec {
                series: vec!["T1".into(), "T2".into(), "T3".into()],
                area: 1.6e-3,
                width: 1.0e-2,
                ..quick
            }),
            _ => None,
        }
    }
}

/// (beta, eta, Kn factor) of a series.
fn series_law(s: &str) -> Result<(f64, f64, f64)> {
    match s {
        "T1" => Ok((1.0, 0.1, 1.0)),
        "T2" => Ok((0.0, 0.0, 1.0)),
        "T3" => Ok((1.0, 0.1, 0.01)),
        _ => Err(Error::Run {
            step: 0,
            msg: format!("unknown series '{s}': expected T1, T2 or T3"),
        }),
    }
}

fn io(path: &Path) -> impl Fn(std::io::Error) -> Error + '_ {
    move |e| Error::io(path, &e)
}

/// Run the study in `out`; returns the summaries in (series, a) order.
pub fn run_study(spec: &StudySpec, deck: &Path, out: &Path, quiet: bool) -> Result<Vec<Summary>> {
    std::fs::create_dir_all(out).map_err(io(out))?;
    let deck = deck.canonicalize().map_err(io(deck))?;
    let exe = match &spec.exe {
        Some(e) => e.clone(),
        None => std::env::current_exe().map_err(|e| Error::io(Path::new("esys-rs"), &e))?,
    };
    // one job per (series, a), in a fixed order
    let mut jobs: Vec<(String, f64, PathBuf, Vec<String>)> = Vec::new();
    for &a in &spec.aspect_ratios {
        let li = (spec.area / a).sqrt();
        let hi = (spec.area * a).sqrt();
        let floor_length = li * (1.0 + 2.0 * laws::lajeunesse_runout(a)) + 0.01;
        let cs = ColumnSpec::new(
            li,
            hi,
            spec.width,
            floor_length,
            spec.r_min,
            spec.r_max,
            spec.seed,
        );
        let (geo, _) = column(&cs).map_err(|m| Error::Run { step: 0, msg: m })?;
        let geo_text = write_geo(&geo);
        for s in &spec.series {
            let (beta, eta, kf) = series_law(s)?;
            let dir = out.join(format!("{s}_a{a:.2}"));
            std::fs::create_dir_all(&dir).map_err(io(&dir))?;
            let gp = dir.join("column.geo");
            std::fs::write(&gp, &geo_text).map_err(io(&gp))?;
            let kn = spec.kn * kf;
            // softer contacts: a time step of the same fraction of sqrt(m/k)
            let dt = spec.dt * kf.sqrt().recip();
            let args = vec![
                "geo=column.geo".to_string(),
                format!("series={s}"),
                format!("W={}", spec.width),
                format!("Li={li}"),
                format!("Hi={hi}"),
                format!("floorLength={floor_length}"),
                format!("rMax={}", spec.r_max),
                format!("rMean={}", 0.5 * (spec.r_min + spec.r_max)),
                format!("Kn={kn}"),
                format!("dt={dt}"),
                format!("beta={beta}"),
                format!("eta={eta}"),
                "settleBeta=1".into(),
                "settleEta=0.1".into(),
                format!("settleT={}", spec.settle_t),
                format!("runT={}", spec.run_t),
            ];
            jobs.push((s.clone(), a, dir, args));
        }
    }
    let n = jobs.len();
    let mut results: Vec<Option<Result<Summary>>> = (0..n).map(|_| None).collect();
    let mut next = 0usize;
    let mut running: Vec<(usize, std::process::Child, std::time::Instant)> = Vec::new();
    while next < n || !running.is_empty() {
        while running.len() < spec.jobs.max(1) && next < n {
            let (s, a, dir, args) = &jobs[next];
            if !quiet {
                eprintln!("study: start {s} a = {a} in {}", dir.display());
            }
            let log = std::fs::File::create(dir.join("run.log")).map_err(io(dir))?;
            let child = std::process::Command::new(&exe)
                .current_dir(dir)
                .arg("run")
                .arg("--threads")
                .arg("1")
                .arg("--quiet")
                .arg(&deck)
                .args(args)
                .stdout(log.try_clone().map_err(io(dir))?)
                .stderr(log)
                .spawn()
                .map_err(|e| Error::io(&exe, &e))?;
            running.push((next, child, std::time::Instant::now()));
            next += 1;
        }
        std::thread::sleep(std::time::Duration::from_millis(200));
        let mut k = 0;
        while k < running.len() {
            let done = running[k].1.try_wait().map_err(|e| Error::io(&exe, &e))?;
            if let Some(status) = done {
                let (idx, _, t0) = running.remove(k);
                let wall = t0.elapsed().as_secs_f64();
                let (s, a, dir, _) = &jobs[idx];
                let r = if status.success() {
                    std::fs::write(dir.join("wall_s.txt"), format!("{wall:.2}\n"))
                        .map_err(io(dir))?;
                    analyze(dir)
                } else {
                    Err(Error::Run {
                        step: 0,
                        msg: format!(
                            "the {s} run at a = {a} failed ({status}); see {}",
                            dir.join("run.log").display()
                        ),
                    })
                };
                if !quiet {
                    match &r {
                        Ok(x) => eprintln!(
                            "study: done {s} a = {a:.2} (measured {:.2}): run-out {:.2}, Hf/Li {:.2}, E_diss/E0 {:.3}, {wall:.0} s",
                            x.aspect_ratio, x.runout_normalised, x.height_normalised, x.ediss_fraction
                        ),
                        Err(e) => eprintln!("study: {e}"),
                    }
                }
                results[idx] = Some(r);
            } else {
                k += 1;
            }
        }
    }
    let mut sums = Vec::new();
    for r in results.into_iter().flatten() {
        sums.push(r?);
    }
    figures(&sums, out)?;
    Ok(sums)
}

/// Fig. 8 (run-out and height vs a, with Lube and Lajeunesse) and Fig. 11 (E_diss/E0 vs a), and
/// the study table.
pub fn figures(sums: &[Summary], out: &Path) -> Result<()> {
    let mut series: Vec<String> = sums.iter().map(|s| s.series.clone()).collect();
    series.dedup();
    series.sort();
    series.dedup();
    let amax = sums.iter().map(|s| s.aspect_ratio).fold(1.0, f64::max) * 1.1;
    let grid: Vec<f64> = (1..=100).map(|k| amax * k as f64 / 100.0).collect();
    let mut p = Plot::new(
        "Normalised run-out (Fig. 8a)",
        "a = Hi / Li",
        "(Lf - Li) / Li",
    );
    let mut h = Plot::new(
        "Normalised deposit height (Fig. 8b)",
        "a = Hi / Li",
        "Hf / Li",
    );
    let mut e = Plot::new("Dissipated energy (Fig. 11)", "a = Hi / Li", "E_diss / E0");
    for s in &series {
        let pick = |f: &dyn Fn(&Summary) -> f64| -> Vec<(f64, f64)> {
            let mut v: Vec<(f64, f64)> = sums
                .iter()
                .filter(|x| &x.series == s)
                .map(|x| (x.aspect_ratio, f(x)))
                .collect();
            v.sort_by(|a, b| a.0.total_cmp(&b.0));
            v
        };
        p.series
            .push(Series::scatter(s.clone(), pick(&|x| x.runout_normalised)));
        h.series
            .push(Series::scatter(s.clone(), pick(&|x| x.height_normalised)));
        e.series
            .push(Series::scatter(s.clone(), pick(&|x| x.ediss_fraction)));
    }
    p.series.extend(laws::runout_series(&grid));
    h.series.extend(laws::height_series(&grid));
    for (name, plot) in [
        ("fig8_runout.svg", &p),
        ("fig8_height.svg", &h),
        ("fig11_dissipation.svg", &e),
    ] {
        let path = out.join(name);
        std::fs::write(&path, plot.render()).map_err(io(&path))?;
    }
    let f = |v: Option<f64>, d: usize| v.map_or("n/a".to_string(), |x| format!("{x:.d$}"));
    let mut md = String::from("# Column-collapse study\n\n| series | a | particles | (Lf-Li)/Li | Hf/Li | E_diss/E0 | failure angle | T peak Ek | T rest | max Ek_rot/Ek | px^2/p^2 plateau | peak flux section | closure | wall s |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
    for s in sums {
        let _ = writeln!(
            md,
            "| {} | {:.2} | {} | {:.2} | {:.2} | {:.3} | {} | {} | {} | {} | {} | {} | {} | {} |",
            s.series,
            s.aspect_ratio,
            s.n_particles,
            s.runout_normalised,
            s.height_normalised,
            s.ediss_fraction,
            f(s.failure_angle_deg, 1),
            f(s.t_peak_ek, 2),
            f(s.t_rest, 2),
            f(s.ek_rot_max_fraction, 3),
            f(s.px2_share_plateau, 3),
            s.peak_flux_section.clone().unwrap_or("n/a".into()),
            s.energy_closure_max_rel_error
                .map_or("n/a".into(), |x| format!("{x:.1e}")),
            f(s.wall_s, 0)
        );
    }
    md.push_str("\nFigures: fig8_runout.svg, fig8_height.svg, fig11_dissipation.svg; per run: <series>_a<a>/analysis/summary.md.\n");
    let path = out.join("study.md");
    std::fs::write(&path, md).map_err(io(&path))?;
    Ok(())
}
