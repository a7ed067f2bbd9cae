//! A fuzz campaign: seeds checked first, then mutants run one at a time until the budget is
//! spent, each in a fresh folder; outcomes counted and crash classes kept in a [`Store`].

use crate::classify::{self, FilesRule, Outcome, Verdict};
use crate::corpus::Seed;
use crate::exec::{self, Limits, RunResult};
use crate::minimize;
use crate::mutate::{self, Ctx};
use crate::rng::Rng;
use crate::snapshot;
use crate::store::{Class, Finding, Store};
use crate::target::Target;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

/// Paths outside the run folder that mutants aim at (absolute names, `..` escapes).
const OUTSIDE: &[&str] = &[
    "/tmp/esys_fuzz_escape",
    "/tmp/esys_fuzz_abs",
    "/tmp/esys_fuzz_abs.txt",
];

#[derive(Clone, Copy, Debug)]
pub enum Budget {
    Iterations(u64),
    Seconds(u64),
}

pub struct Config {
    pub exe: PathBuf,
    pub target: Target,
    pub budget: Budget,
    pub seed: u64,
    pub out: Option<PathBuf>,
    pub limits: Limits,
    pub minimize: bool,
    pub progress: bool,
}

#[derive(Default, Debug)]
pub struct Stats {
    pub mutants: u64,
    pub counts: BTreeMap<Outcome, u64>,
    /// Clean errors whose line names file:line:col.
    pub located: u64,
    pub classes: BTreeMap<String, Class>,
    /// Seeds left out, with why: an unmutated seed that already fails or runs long would only
    /// make noise.
    pub dropped: Vec<String>,
    pub command: String,
}

impl Stats {
    pub fn count(&self, o: Outcome) -> u64 {
        self.counts.get(&o).copied().unwrap_or(0)
    }

    pub fn failures(&self) -> u64 {
        Outcome::ALL
            .iter()
            .filter(|o| o.is_failure())
            .map(|&o| self.count(o))
            .sum()
    }

    /// One line per outcome, then the classes kept.
    pub fn report(&self) -> String {
        let mut s = format!("mutants: {}\n", self.mutants);
        for o in Outcome::ALL {
            s += &format!("{}: {}", o.name(), self.count(o));
            if o == Outcome::CleanError {
                s += &format!(" (located {})", self.located);
            }
            s.push('\n');
        }
        for (sig, c) in &self.classes {
            let at = c
                .folder
                .as_ref()
                .map_or("-".into(), |p| p.display().to_string());
            s += &format!("class [{}x] {sig}\n    {}\n    {at}\n", c.hits, c.detail);
        }
        for d in &self.dropped {
            s += &format!("seed dropped: {d}\n");
        }
        s
    }

    /// The classes of the outcomes that count as bugs.
    pub fn failure_classes(&self) -> Vec<(&String, &Class)> {
        let bad: Vec<&str> = Outcome::ALL
            .iter()
            .filter(|o| o.is_failure())
            .map(|o| o.name())
            .collect();
        self.classes
            .iter()
            .filter(|(_, c)| bad.contains(&c.outcome))
            .collect()
    }
}

/// The folder all of this process's runs are staged under.
fn work_root() -> PathBuf {
    std::env::temp_dir().join(format!("esys-fuzz-{}", std::process::id()))
}

/// Stage `seed`'s files with `data` as its file into a fresh folder `tag` under the work root.
pub fn stage(seed: &Seed, data: &[u8], tag: &str) -> std::io::Result<PathBuf> {
    let dir = work_root().join(tag);
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir)?;
    for (name, bytes) in &seed.staged {
        std::fs::write(dir.join(name), bytes)?;
    }
    std::fs::write(dir.join(&seed.file), data)?;
    Ok(dir)
}

/// One run of one input.
pub struct Trial {
    pub verdict: Verdict,
    pub result: RunResult,
    pub changes: Vec<String>,
    pub args: Vec<String>,
}

/// Stage, run, snapshot and classify one input, then remove its folder.
pub fn trial(cfg: &Config, seed: &Seed, data: &[u8], tag: &str) -> std::io::Result<Trial> {
    let dir = stage(seed, data, tag)?;
    let before = snapshot::list(&dir);
    let args = cfg.target.args_for(&seed.file);
    let env = [("RUST_BACKTRACE", "0")];
    let result = exec::run(&cfg.exe, &args, &dir, &limits_for(cfg), &env)?;
    let after = snapshot::list(&dir);
    let mut changes = snapshot::diff(&before, &after, &cfg.target.ignore);
    let status = std::fs::read_to_string(dir.join("esys-rs.status")).ok();
    let _ = std::fs::remove_dir_all(&dir);
    let escapes = escapes(tag, &changes);
    let mut verdict = classify::classify(&result, &changes, cfg.target.files, status.as_deref());
    if verdict.outcome == Outcome::Panic && verdict.signature.contains("/rustc/") {
        verdict.signature = refine_panic(cfg, seed, data, &args).unwrap_or(verdict.signature);
    }
    if matches!(verdict.outcome, Outcome::Abort | Outcome::Hang) {
        // no backtrace for these: what the mutation changed tells the classes apart
        verdict.signature = format!("{} [{}]", verdict.signature, change_label(&seed.data, data));
    }
    // a deck may write outside its folder when it runs and succeeds; nowhere else
    let judged = cfg.target.files == FilesRule::Never || verdict.outcome != Outcome::Ok;
    let escapes: Vec<String> = escapes
        .into_iter()
        .filter(|e| judged || e.as_str() == "+ pwned" || e.ends_with("/pwned"))
        .collect();
    let crashed = matches!(
        verdict.outcome,
        Outcome::Panic | Outcome::Abort | Outcome::Hang
    );
    if !escapes.is_empty() && !crashed {
        verdict = Verdict {
            outcome: Outcome::FilesLeft,
            located: false,
            signature: format!(
                "files_left outside the run folder or injected ({})",
                escapes[0]
            ),
            detail: format!("{}; {}", escapes.join(", "), verdict.detail),
        };
        changes.extend(escapes);
    }
    Ok(Trial {
        verdict,
        result,
        changes,
        args,
    })
}

/// A target that must be bounded gets no grace after its time limit: any time-out is a hang.
fn limits_for(cfg: &Config) -> Limits {
    let mut l = cfg.limits.clone();
    if !cfg.target.may_run_long {
        l.grace = Duration::ZERO;
    }
    l
}

/// The first line the mutant changed or added, normalised (digits `N`, runs of one character
/// shortened, cut at 48 characters): `_z = ((((1` of any depth is one class.
pub fn change_label(seed: &[u8], mutant: &[u8]) -> String {
    let a: Vec<&[u8]> = seed.split(|&b| b == b'\n').collect();
    let b: Vec<&[u8]> = mutant.split(|&b| b == b'\n').collect();
    let same = a.iter().zip(&b).take_while(|(x, y)| x == y).count();
    let Some(line) = b.get(same) else {
        return "lines deleted".into();
    };
    let text = String::from_utf8_lossy(line);
    let mut out = String::new();
    let mut run = 0;
    for c in classify::normalise(text.trim()).chars() {
        run = if out.ends_with(c) { run + 1 } else { 0 };
        if run < 3 {
            out.push(c);
        }
        if out.chars().count() >= 48 {
            break;
        }
    }
    out
}

/// A panic inside the standard library (capacity overflow, slicing) is located by the first
/// frame of esys-rs's own source in a backtrace: run again with RUST_BACKTRACE=1.
fn refine_panic(cfg: &Config, seed: &Seed, data: &[u8], args: &[String]) -> Option<String> {
    let text = backtrace(cfg, seed, data, args)?;
    let std_loc = text
        .split("panicked at ")
        .nth(1)?
        .split(":\n")
        .next()?
        .to_string();
    let own = first_own_frame(&text)?;
    Some(format!(
        "panic at {own} (in {})",
        std_loc.rsplit('/').next().unwrap_or("")
    ))
}

/// Stderr of a run with RUST_BACKTRACE=1 (in a folder of its own).
pub fn backtrace(cfg: &Config, seed: &Seed, data: &[u8], args: &[String]) -> Option<String> {
    let dir = stage(seed, data, "backtrace").ok()?;
    let env = [("RUST_BACKTRACE", "1")];
    let r = exec::run(&cfg.exe, args, &dir, &cfg.limits, &env).ok();
    let _ = std::fs::remove_dir_all(&dir);
    Some(r?.stderr_text())
}

/// The first frame of esys-rs's own code in a backtrace: its function, and the first source
/// location of esys-rs's at or below it (an inlined frame has none of its own).
fn first_own_frame(text: &str) -> Option<String> {
    let lines: Vec<&str> = text.lines().map(str::trim).collect();
    let i = lines.iter().position(|l| l.contains(": esys_rs::"))?;
    let func = lines[i].split_once(": ")?.1;
    let own = |l: &&str| l.contains("src/") && !l.starts_with("/rustc/") && !l.contains(".cargo/");
    let at = lines[i..]
        .iter()
        .filter_map(|l| l.strip_prefix("at "))
        .find(own);
    Some(match at {
        Some(a) => format!("{func} ({})", a.find("/src/").map_or(a, |k| &a[k + 1..])),
        None => func.to_string(),
    })
}

/// Files a run made outside its folder (removed again) or an injected payload's file inside it.
fn escapes(tag: &str, changes: &[String]) -> Vec<String> {
    let mut found: Vec<String> = changes
        .iter()
        .filter(|c| c.as_str() == "+ pwned" || (c.starts_with("+ ") && c.ends_with("/pwned")))
        .cloned()
        .collect();
    if let Ok(rd) = std::fs::read_dir(work_root()) {
        for e in rd.flatten() {
            if e.file_name() != tag {
                found.push(format!("+ ../{}", e.file_name().to_string_lossy()));
                let _ =
                    std::fs::remove_dir_all(e.path()).or_else(|_| std::fs::remove_file(e.path()));
            }
        }
    }
    for p in OUTSIDE {
        if Path::new(p).exists() {
            found.push(format!("+ {p}"));
            let _ = std::fs::remove_file(p);
        }
    }
    found
}

/// Run the unmutated seeds; keep those that end quickly and without a failure.
fn calibrate(cfg: &Config, stats: &mut Stats) -> std::io::Result<Vec<Seed>> {
    let mut keep = Vec::new();
    for s in &cfg.target.seeds {
        let t = trial(cfg, s, &s.data, "seed")?;
        let o = t.verdict.outcome;
        if o.is_failure() || o == Outcome::Slow {
            stats
                .dropped
                .push(format!("{} ({}: {})", s.origin, o.name(), t.verdict.detail));
        } else {
            keep.push(s.clone());
        }
    }
    Ok(keep)
}

/// Run the campaign `cfg` describes.
pub fn run(cfg: &Config) -> std::io::Result<Stats> {
    let mut stats = Stats {
        command: format!("{} {}", cfg.exe.display(), cfg.target.argv.join(" ")),
        ..Stats::default()
    };
    let seeds = calibrate(cfg, &mut stats)?;
    if seeds.is_empty() {
        return Err(std::io::Error::other("no usable seed"));
    }
    let donors: Vec<&[u8]> = seeds.iter().map(|s| s.data.as_slice()).collect();
    let ctx = Ctx { donors: &donors };
    let mut store = Store::new(cfg.out.clone());
    let start = Instant::now();
    for i in 0.. {
        if spent(cfg.budget, i, start) {
            break;
        }
        let mut rng = Rng::for_iteration(cfg.seed, i);
        let seed = rng.pick(&seeds);
        let mut data = seed.data.clone();
        let ops = mutate::mutate(&mut rng, &mut data, cfg.target.grammar, &ctx);
        let tag = format!("{}-{i}", cfg.target.kind.name());
        let t = trial(cfg, seed, &data, &tag)?;
        tally(&mut stats, &t.verdict);
        if t.verdict.outcome.is_kept() {
            let notes = format!(
                "seed: {} iteration: {i}\nfrom: {}\nmutators: {}\nelapsed: {:?}\nending: {:?}\nchanges:\n{}",
                cfg.seed,
                seed.origin,
                ops.join(", "),
                t.result.elapsed,
                t.result.ending,
                t.changes.join("\n")
            );
            let files = staged_files(seed, &data);
            let f = Finding {
                verdict: &t.verdict,
                files: &files,
                exe: &cfg.exe,
                args: &t.args,
                stderr: &t.result.stderr,
                stdout: &t.result.stdout,
                notes,
            };
            if let Some(dir) = store.keep(&f)? {
                if t.verdict.outcome == Outcome::Panic {
                    let bt = backtrace(cfg, seed, &data, &t.args).unwrap_or_default();
                    std::fs::write(dir.join("backtrace.txt"), bt)?;
                }
                let quick = t.result.elapsed < Duration::from_secs(1);
                if cfg.minimize
                    && quick
                    && matches!(
                        t.verdict.outcome,
                        Outcome::Panic | Outcome::Abort | Outcome::FilesLeft
                    )
                {
                    minimise_into(cfg, seed, &data, &t.verdict, &dir)?;
                }
            }
        }
        if cfg.progress && (i + 1) % 500 == 0 {
            eprintln!(
                "esys-fuzz: {} mutants, {} failures, {:.0?}",
                i + 1,
                stats.failures(),
                start.elapsed()
            );
        }
    }
    stats.classes = store.classes;
    let _ = std::fs::remove_dir_all(work_root());
    Ok(stats)
}

fn spent(b: Budget, i: u64, start: Instant) -> bool {
    match b {
        Budget::Iterations(n) => i >= n,
        Budget::Seconds(s) => start.elapsed() >= Duration::from_secs(s),
    }
}

fn tally(stats: &mut Stats, v: &Verdict) {
    stats.mutants += 1;
    *stats.counts.entry(v.outcome).or_insert(0) += 1;
    if v.outcome == Outcome::CleanError && v.located {
        stats.located += 1;
    }
}

fn staged_files(seed: &Seed, data: &[u8]) -> Vec<(String, Vec<u8>)> {
    let mut files = seed.staged.clone();
    files.push((seed.file.clone(), data.to_vec()));
    files
}

/// Shrink a crashing input line by line while it crashes the same way; written beside `input/`
/// as `minimal/`.
fn minimise_into(
    cfg: &Config,
    seed: &Seed,
    data: &[u8],
    v: &Verdict,
    dir: &Path,
) -> std::io::Result<()> {
    // the part of the signature that does not depend on where the input differs from its seed
    let base = |v: &Verdict| v.signature.split(" [").next().unwrap_or("").to_string();
    // a bound in time as well as in tries: a crash that takes seconds to show would otherwise
    // hold the campaign for many minutes
    let deadline = Instant::now() + Duration::from_secs(60);
    let still = |cand: &[u8]| {
        Instant::now() < deadline
            && trial(cfg, seed, cand, "min")
                .is_ok_and(|t| t.verdict.outcome == v.outcome && base(&t.verdict) == base(v))
    };
    let small = minimize::lines(data, still, 300);
    let min = dir.join("minimal");
    std::fs::create_dir_all(&min)?;
    for (name, bytes) in staged_files(seed, &small) {
        std::fs::write(min.join(name), bytes)?;
    }
    Ok(())
}
