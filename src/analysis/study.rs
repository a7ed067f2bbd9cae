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

/// Runs in flight at most (`jobs`): each is a process with its own memory.
pub const MAX_JOBS: usize = 64;
/// Runs in one study at most (series x aspect ratios).
pub const MAX_RUNS: usize = 1000;

/// (beta, eta, Kn factor) of a series.
fn series_law(s: &str) -> Result<(f64, f64, f64)> {
    match s {
        "T1" => Ok((1.0, 0.1, 1.0)),
        "T2" => Ok((0.0, 0.0, 1.0)),
        "T3" => Ok((1.0, 0.1, 0.01)),
        _ => Err(Error::msg(format!(
            "study: unknown series '{s}': expected T1, T2 or T3"
        ))),
    }
}

fn io(path: &Path) -> impl Fn(std::io::Error) -> Error + '_ {
    move |e| Error::io(path, &e)
}

fn finite_positive(name: &str, v: f64) -> Result<()> {
    if v.is_finite() && v > 0.0 {
        Ok(())
    } else {
        Err(Error::msg(format!(
            "study: {name} must be a finite number > 0, found {v}"
        )))
    }
}

/// The folder of one run.
fn run_dir_name(series: &str, a: f64) -> String {
    format!("{series}_a{a:.2}")
}

impl StudySpec {
    /// Every value the study uses, checked before any folder is made or process started.
    pub fn validate(&self) -> Result<()> {
        if self.series.is_empty() || self.aspect_ratios.is_empty() {
            return Err(Error::msg(
                "study: give at least one series and one aspect ratio",
            ));
        }
        for s in &self.series {
            series_law(s)?;
        }
        for &a in &self.aspect_ratios {
            finite_positive("each aspect ratio", a)?;
        }
        for (name, v) in [
            ("the area", self.area),
            ("the width", self.width),
            ("r_min", self.r_min),
            ("r_max", self.r_max),
            ("Kn", self.kn),
            ("dt", self.dt),
            ("the run time", self.run_t),
        ] {
            finite_positive(name, v)?;
        }
        if !(self.settle_t.is_finite() && self.settle_t >= 0.0) {
            return Err(Error::msg(format!(
                "study: the settling time must be a finite number >= 0, found {}",
                self.settle_t
            )));
        }
        if !(1..=MAX_JOBS).contains(&self.jobs) {
            return Err(Error::msg(format!(
                "study: jobs must lie in 1..={MAX_JOBS}, found {}",
                self.jobs
            )));
        }
        let n = self.series.len() * self.aspect_ratios.len();
        if n > MAX_RUNS {
            return Err(Error::msg(format!(
                "study: {n} runs (series x aspect ratios), more than {MAX_RUNS}"
            )));
        }
        // two runs in one folder would overwrite each other's outputs
        let mut names: Vec<String> = Vec::new();
        for s in &self.series {
            for &a in &self.aspect_ratios {
                let d = run_dir_name(s, a);
                if names.contains(&d) {
                    return Err(Error::msg(format!(
                        "study: series {s} at a = {a} is given twice (both would run in {d})"
                    )));
                }
                names.push(d);
            }
        }
        Ok(())
    }
}

/// One run of the study: its series, aspect ratio, folder and deck arguments.
struct Job {
    series: String,
    a: f64,
    dir: PathBuf,
    args: Vec<String>,
}

/// The column of aspect ratio `a` and the deck arguments common to its series.
fn column_for(spec: &StudySpec, a: f64) -> Result<(ColumnSpec, f64, f64)> {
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
    cs.validate()
        .map_err(|m| Error::msg(format!("study: the column at a = {a}: {m}")))?;
    Ok((cs, li, hi))
}

fn deck_args(spec: &StudySpec, s: &str, cs: &ColumnSpec) -> Result<Vec<String>> {
    let (beta, eta, kf) = series_law(s)?;
    let kn = spec.kn * kf;
    // softer contacts: a time step of the same fraction of sqrt(m/k)
    let dt = spec.dt * kf.sqrt().recip();
    Ok(vec![
        "geo=column.geo".to_string(),
        format!("series={s}"),
        format!("W={}", spec.width),
        format!("Li={}", cs.li),
        format!("Hi={}", cs.hi),
        format!("floorLength={}", cs.floor_length),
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
    ])
}

/// Pack every column and write each run's folder with its .geo; one job per (series, a), in a
/// fixed order. Every column is checked before the first folder is made.
fn prepare(spec: &StudySpec, out: &Path) -> Result<Vec<Job>> {
    let columns = spec
        .aspect_ratios
        .iter()
        .map(|&a| column_for(spec, a).map(|c| (a, c.0)))
        .collect::<Result<Vec<_>>>()?;
    std::fs::create_dir_all(out).map_err(io(out))?;
    let mut jobs = Vec::new();
    for (a, cs) in columns {
        // packing a column takes a moment: stop between columns as between runs
        if let Some(sig) = crate::interrupt::requested() {
            return Err(Error::msg(format!(
                "study interrupted by {sig} while packing the columns; no run was started"
            )));
        }
        let (geo, _) = column(&cs).map_err(|m| Error::msg(format!("study: a = {a}: {m}")))?;
        let geo_text = write_geo(&geo);
        for s in &spec.series {
            let dir = out.join(run_dir_name(s, a));
            std::fs::create_dir_all(&dir).map_err(io(&dir))?;
            let gp = dir.join("column.geo");
            std::fs::write(&gp, &geo_text).map_err(io(&gp))?;
            jobs.push(Job {
                series: s.clone(),
                a,
                dir,
                args: deck_args(spec, s, &cs)?,
            });
        }
    }
    Ok(jobs)
}

/// Run the study in `out`; returns the summaries in (series, a) order. A failed run, a failed
/// analysis or Ctrl-C/SIGTERM stops the whole study (the runs still going are stopped too), so
/// no table or figure is ever built on part of the runs.
pub fn run_study(spec: &StudySpec, deck: &Path, out: &Path, quiet: bool) -> Result<Vec<Summary>> {
    spec.validate()?;
    let deck = deck.canonicalize().map_err(io(deck))?;
    let exe = match &spec.exe {
        Some(e) => e.clone(),
        None => std::env::current_exe().map_err(|e| Error::io(Path::new("esys-rs"), &e))?,
    };
    let jobs = prepare(spec, out)?;
    let mut pool = Pool {
        exe: &exe,
        deck: &deck,
        quiet,
        running: Vec::new(),
    };
    let r = pool.run_all(&jobs, spec.jobs);
    if r.is_err() {
        pool.stop_all();
    }
    let sums = r?;
    figures(&sums, out)?;
    Ok(sums)
}

/// How long a stopped run may take to flush its outputs before it is killed.
const STOP_GRACE: std::time::Duration = std::time::Duration::from_secs(10);

/// The `esys-rs run` child processes of a study.
struct Pool<'a> {
    exe: &'a Path,
    deck: &'a Path,
    quiet: bool,
    running: Vec<(usize, std::process::Child, std::time::Instant)>,
}

impl Pool<'_> {
    fn start(&mut self, idx: usize, job: &Job) -> Result<()> {
        if !self.quiet {
            eprintln!(
                "study: start {} a = {} in {}",
                job.series,
                job.a,
                job.dir.display()
            );
        }
        let lp = job.dir.join("run.log");
        let log = std::fs::File::create(&lp).map_err(io(&lp))?;
        let mut cmd = std::process::Command::new(self.exe);
        cmd.current_dir(&job.dir)
            .arg("run")
            .arg("--threads")
            .arg("1")
            .arg("--quiet")
            .arg(self.deck)
            .args(&job.args)
            .stdout(log.try_clone().map_err(io(&lp))?)
            .stderr(log);
        // the study alone hears Ctrl-C and stops its runs once (SIGTERM: they flush and mark
        // themselves incomplete); a second signal from the terminal would kill them mid-write
        crate::crosscheck::process::own_group(&mut cmd);
        let child = cmd.spawn().map_err(|e| Error::io(self.exe, &e))?;
        self.running.push((idx, child, std::time::Instant::now()));
        Ok(())
    }

    fn run_all(&mut self, jobs: &[Job], width: usize) -> Result<Vec<Summary>> {
        let mut results: Vec<Option<Summary>> = (0..jobs.len()).map(|_| None).collect();
        let mut next = 0usize;
        while next < jobs.len() || !self.running.is_empty() {
            if let Some(sig) = crate::interrupt::requested() {
                return Err(Error::msg(format!(
                    "study interrupted by {sig}: the runs still going were stopped (their folders are marked incomplete); no summary was written"
                )));
            }
            while self.running.len() < width && next < jobs.len() {
                self.start(next, &jobs[next])?;
                next += 1;
            }
            std::thread::sleep(std::time::Duration::from_millis(200));
            while let Some((idx, summary)) = self.reap(jobs)? {
                results[idx] = Some(summary);
            }
        }
        Ok(results.into_iter().flatten().collect())
    }

    /// One finished run, analysed; `None` when none has finished.
    fn reap(&mut self, jobs: &[Job]) -> Result<Option<(usize, Summary)>> {
        for k in 0..self.running.len() {
            let Some(status) = self.running[k].1.try_wait().map_err(io(self.exe))? else {
                continue;
            };
            let (idx, _, t0) = self.running.remove(k);
            let wall = t0.elapsed().as_secs_f64();
            let job = &jobs[idx];
            if crate::interrupt::requested().is_none() && !status.success() {
                return Err(Error::msg(format!(
                    "study stopped: the {} run at a = {} failed ({status}); see {}",
                    job.series,
                    job.a,
                    job.dir.join("run.log").display()
                )));
            }
            if crate::interrupt::requested().is_some() {
                // the run was stopped by the same signal: run_all reports it
                return Ok(None);
            }
            let s = analyse_run(job, wall)?;
            if !self.quiet {
                eprintln!(
                    "study: done {} a = {:.2} (measured {:.2}): run-out {:.2}, Hf/Li {:.2}, E_diss/E0 {:.3}, {wall:.0} s",
                    job.series, job.a, s.aspect_ratio, s.runout_normalised, s.height_normalised, s.ediss_fraction
                );
            }
            return Ok(Some((idx, s)));
        }
        Ok(None)
    }

    /// Ask every run still going to stop (SIGTERM: it flushes and marks its outputs incomplete),
    /// then kill what has not stopped after [`STOP_GRACE`].
    fn stop_all(&mut self) {
        for (_, c, _) in &self.running {
            // SAFETY: kill(2) with a pid this process spawned and has not reaped yet
            unsafe {
                libc::kill(c.id() as libc::pid_t, libc::SIGTERM);
            }
        }
        let until = std::time::Instant::now() + STOP_GRACE;
        for (_, c, _) in &mut self.running {
            while matches!(c.try_wait(), Ok(None)) && std::time::Instant::now() < until {
                std::thread::sleep(std::time::Duration::from_millis(50));
            }
            let _ = c.kill();
            let _ = c.wait();
        }
        self.running.clear();
    }
}

/// A finished run's summary: only a run its status file calls complete is analysed.
fn analyse_run(job: &Job, wall: f64) -> Result<Summary> {
    crate::output::status::require_complete(&job.dir)
        .map_err(|m| Error::msg(format!("study stopped: {m}")))?;
    let wp = job.dir.join("wall_s.txt");
    std::fs::write(&wp, format!("{wall:.2}\n")).map_err(io(&wp))?;
    analyze(&job.dir)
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
