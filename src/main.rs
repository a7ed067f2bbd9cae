//! The `esys-rs` command: `run DECK [ARGS]`, `check DECK`, `pack-column`, `analyze RUN_DIR`,
//! `study`.

use clap::{Parser, Subcommand};
use std::path::PathBuf;
use std::process::ExitCode;

#[derive(Parser)]
#[command(
    name = "esys-rs",
    version,
    about = "Run ESyS-Particle decks on a Rust DEM engine"
)]
struct Cli {
    #[command(subcommand)]
    cmd: Cmd,
}

#[derive(Subcommand)]
enum Cmd {
    /// Run a deck like `esysparticle deck.py [args]`; outputs land in the current directory.
    Run {
        deck: PathBuf,
        /// Worker threads (default: all cores). Results are bit-identical at any count.
        #[arg(long)]
        threads: Option<usize>,
        /// Hide the progress bar.
        #[arg(long)]
        quiet: bool,
        /// Arguments passed to the deck as sys.argv[1:].
        #[arg(trailing_var_arg = true, allow_hyphen_values = true)]
        args: Vec<String>,
    },
    /// Parse and bind the deck without running time steps, writing no file; report errors with
    /// file:line:col. A `.toml` is a cross-checker case: validated, every code's input generated
    /// in memory, nothing run.
    Check {
        deck: PathBuf,
        #[arg(trailing_var_arg = true, allow_hyphen_values = true)]
        args: Vec<String>,
    },
    /// Write a column packing (fixed rough floor, tag 1; loose column, tag 2) as a .geo in ESyS's
    /// frame (X' periodic width, Y' up, Z' run-out), for collapse.py to settle.
    PackColumn {
        /// Column length Li and wanted settled height Hi (m).
        #[arg(long)]
        li: f64,
        #[arg(long)]
        hi: f64,
        /// Out-of-plane periodic width (m).
        #[arg(long, default_value_t = 0.01)]
        width: f64,
        /// Floor length along the run-out (m).
        #[arg(long)]
        floor_length: f64,
        #[arg(long, default_value_t = 0.5e-3)]
        r_min: f64,
        #[arg(long, default_value_t = 1.0e-3)]
        r_max: f64,
        #[arg(long, default_value_t = 2015)]
        seed: u64,
        #[arg(short, long)]
        out: PathBuf,
    },
    /// Analyse a collapse.py run directory: CSVs, SVG plots and summary.{md,html,json} in
    /// RUN_DIR/analysis.
    Analyze { run_dir: PathBuf },
    /// Run one case in esys-rs, ESyS-Particle, LIGGGHTS and YADE and compare them (and against the
    /// stored reference outputs): DIR/report.html, report.md, summary.json. Exit status 0 only
    /// when every check passes.
    Compare {
        case: PathBuf,
        #[arg(long)]
        out: PathBuf,
        /// The repository root holding reference_data/ (default: the current folder).
        #[arg(long, default_value = ".")]
        root: PathBuf,
        /// Write this run's outputs as the stored references (reference_data/<code>/<case>/).
        #[arg(long)]
        store_reference: bool,
        /// Read a code's outputs from DIR/<code>/ of an earlier complete run instead of running
        /// it again (repeatable; the first folder holding a complete run wins).
        #[arg(long)]
        reuse: Vec<PathBuf>,
        /// Run only these codes of the case (comma-separated).
        #[arg(long, value_delimiter = ',')]
        codes: Option<Vec<String>>,
        /// Use the stored reference of these codes instead of running them (comma-separated).
        #[arg(long, value_delimiter = ',')]
        stored: Vec<String>,
        /// Each code's wall-clock limit in seconds (default: the case's `time_limit`, or one
        /// derived from its size).
        #[arg(long)]
        time_limit: Option<f64>,
    },
    /// The paper's parametric study (series T1/T2/T3 over aspect ratios): runs, analyses,
    /// Fig. 8 and Fig. 11, and a JSON array with one object per run.
    Study {
        /// quick (T1, T2 at a = 0.93, 3.26, 5.91, 9.27; ~10 min on 2 cores) or paper.
        #[arg(long, default_value = "quick")]
        preset: String,
        /// Write the summaries here as a JSON array.
        #[arg(long)]
        json: Option<PathBuf>,
        /// Folder for the runs and figures.
        #[arg(long, default_value = "study")]
        out: PathBuf,
        /// The collapse deck.
        #[arg(long, default_value = "esys_scripts/column_collapse/collapse.py")]
        deck: PathBuf,
        /// Aspect ratios (comma-separated), replacing the preset's.
        #[arg(long, value_delimiter = ',')]
        aspect_ratios: Option<Vec<f64>>,
        /// Series (comma-separated: T1, T2, T3), replacing the preset's.
        #[arg(long, value_delimiter = ',')]
        series: Option<Vec<String>>,
        /// Runs at a time (each on one thread).
        #[arg(long)]
        jobs: Option<usize>,
        /// Column area Li*Hi in m^2, replacing the preset's (scales the particle count).
        #[arg(long)]
        area: Option<f64>,
        #[arg(long)]
        quiet: bool,
    },
}

fn fail(e: impl std::fmt::Display) -> ExitCode {
    eprintln!("{e}");
    ExitCode::from(1)
}

/// A cross-checker error: as it is when it already names its place (`file:line:col: error:`),
/// else prefixed with the subcommand.
fn fail_as(cmd: &str, e: String) -> ExitCode {
    if e.contains(": error: ") {
        fail(e)
    } else {
        fail(format!("esys-rs {cmd}: error: {e}"))
    }
}

fn main() -> ExitCode {
    esys_rs::interrupt::install();
    esys_rs::install_panic_hook();
    let cli = Cli::parse();
    // A panic is a bug of esys-rs: whatever the subcommand, say so in one line instead of a raw
    // Rust panic message (the deck runner also cleans up a failed run's files).
    std::panic::catch_unwind(move || real_main(cli)).unwrap_or_else(|payload| {
        eprintln!("{}", esys_rs::internal_error("esys-rs", payload));
        ExitCode::from(70)
    })
}

fn real_main(cli: Cli) -> ExitCode {
    let (deck, args, check, threads, quiet) = match cli.cmd {
        Cmd::PackColumn {
            li,
            hi,
            width,
            floor_length,
            r_min,
            r_max,
            seed,
            out,
        } => {
            let spec = esys_rs::input::pack::ColumnSpec::new(
                li,
                hi,
                width,
                floor_length,
                r_min,
                r_max,
                seed,
            );
            return match esys_rs::input::pack::column(&spec) {
                Ok((g, phi)) => {
                    let text = esys_rs::input::geo::write_geo(&g);
                    if let Err(e) = esys_rs::output::write_whole(&out, text.as_bytes(), &mut vec![])
                    {
                        return fail(e);
                    }
                    let nc = g.particles.iter().filter(|p| p.tag == 2).count();
                    eprintln!(
                        "{}: {} particles ({} floor, {nc} column, solid fraction {phi:.3} before settling)",
                        out.display(),
                        g.particles.len(),
                        g.particles.len() - nc
                    );
                    ExitCode::SUCCESS
                }
                Err(m) => fail(format!("esys-rs: error: {m}")),
            };
        }
        Cmd::Compare {
            case,
            out,
            root,
            store_reference,
            reuse,
            codes,
            stored,
            time_limit,
        } => {
            let exe = std::env::current_exe().unwrap_or_else(|_| "esys-rs".into());
            let opts = esys_rs::crosscheck::Options {
                esys_rs_exe: &exe,
                repo_root: &root,
                store_reference,
                reuse: &reuse,
                time_limit_s: time_limit,
                only: codes.as_deref(),
                stored: &stored,
            };
            return match esys_rs::crosscheck::run_case(&case, &out, &opts) {
                Ok(s) => {
                    let failed: Vec<String> = s
                        .checks
                        .iter()
                        .filter(|c| !c.pass)
                        .map(|c| {
                            format!(
                                "{} ({}): {:.3e} > {:.1e}",
                                c.metric,
                                c.codes.join(" vs "),
                                c.value,
                                c.tolerance
                            )
                        })
                        .collect();
                    println!(
                        "compare {}: {} of {} checks pass; report in {}",
                        s.case,
                        s.checks.len() - failed.len(),
                        s.checks.len(),
                        out.join("report.html").display()
                    );
                    for f in &failed {
                        println!("  FAIL {f}");
                    }
                    if failed.is_empty() {
                        ExitCode::SUCCESS
                    } else {
                        ExitCode::from(1)
                    }
                }
                Err(e) => fail_as("compare", e),
            };
        }
        Cmd::Analyze { run_dir } => {
            return match esys_rs::analysis::column::analyze(&run_dir) {
                Ok(s) => {
                    println!(
                        "{}: a = {:.3}, (Lf-Li)/Li = {:.3}, Hf/Li = {:.3}, E_diss/E0 = {:.4}; report in {}",
                        run_dir.display(),
                        s.aspect_ratio,
                        s.runout_normalised,
                        s.height_normalised,
                        s.ediss_fraction,
                        run_dir.join("analysis/summary.md").display()
                    );
                    ExitCode::SUCCESS
                }
                Err(e) => fail(e),
            };
        }
        Cmd::Study {
            preset,
            json,
            out,
            deck,
            aspect_ratios,
            series,
            jobs,
            area,
            quiet,
        } => {
            let Some(mut spec) = esys_rs::analysis::study::StudySpec::preset(&preset) else {
                return fail(format!(
                    "esys-rs: error: unknown preset '{preset}': expected quick or paper"
                ));
            };
            if let Some(a) = aspect_ratios {
                spec.aspect_ratios = a;
            }
            if let Some(s) = series {
                spec.series = s;
            }
            if let Some(j) = jobs {
                spec.jobs = j;
            }
            if let Some(a) = area {
                spec.area = a;
            }
            return match esys_rs::analysis::study::run_study(&spec, &deck, &out, quiet) {
                Ok(sums) => {
                    if let Some(j) = json {
                        let text = serde_json::to_string_pretty(&sums).expect("plain data");
                        let text = text + "\n";
                        if let Err(e) =
                            esys_rs::output::write_whole(&j, text.as_bytes(), &mut vec![])
                        {
                            return fail(e);
                        }
                    }
                    println!(
                        "study: {} runs; table in {}",
                        sums.len(),
                        out.join("study.md").display()
                    );
                    ExitCode::SUCCESS
                }
                Err(e) => fail(e),
            };
        }
        Cmd::Run {
            deck,
            threads,
            quiet,
            args,
        } => (deck, args, false, threads, quiet),
        Cmd::Check { deck, .. } if deck.extension().is_some_and(|e| e == "toml") => {
            // a cross-checker case: validate it and generate every code's inputs in memory
            return match esys_rs::crosscheck::check_case(&deck) {
                Ok(line) => {
                    println!("{line}");
                    ExitCode::SUCCESS
                }
                Err(e) => fail_as("check", e),
            };
        }
        Cmd::Check { deck, args } => (deck, args, true, None, true),
    };
    if let Some(n) = threads {
        if !(1..=MAX_THREADS).contains(&n) {
            return fail(format!(
                "esys-rs: error: --threads {n}: expected 1 to {MAX_THREADS} worker threads"
            ));
        }
    }
    match run_on_deck_thread(deck, args, check, threads, quiet) {
        Ok(0) => ExitCode::SUCCESS,
        Ok(c) => ExitCode::from(c.clamp(1, 255) as u8),
        Err(e @ esys_rs::error::Error::Interrupted { .. }) => {
            eprintln!("{e}");
            ExitCode::from(130)
        }
        Err(e) => {
            eprintln!("{e}");
            ExitCode::from(1)
        }
    }
}

/// More worker threads than this is a typo, not a machine (each is a thread with its own stack).
const MAX_THREADS: usize = 1024;

/// Evaluate the deck on a thread of its own with a large stack (the evaluator recurses; its depth
/// limits are sized for `DECK_STACK_BYTES`), which is also worker 0 of the rayon pool: the deck's
/// parallel loops then run on it and the other workers, and never hand work off and block (with
/// one thread that handoff, several times per step, cost a third of the run time).
fn run_on_deck_thread(
    deck: PathBuf,
    args: Vec<String>,
    check: bool,
    threads: Option<usize>,
    quiet: bool,
) -> esys_rs::error::Result<i32> {
    let body = move || {
        let mut builder = rayon::ThreadPoolBuilder::new().use_current_thread();
        if let Some(n) = threads {
            builder = builder.num_threads(n);
        }
        let pool = builder.build().map_err(|e| {
            esys_rs::error::Error::msg(format!("cannot start the worker threads: {e}"))
        })?;
        pool.install(|| esys_rs::run_deck(&deck, args, check, !quiet))
    };
    std::thread::Builder::new()
        .name("deck".into())
        .stack_size(esys_rs::DECK_STACK_BYTES)
        .spawn(body)
        .map_err(|e| esys_rs::error::Error::msg(format!("cannot start the deck thread: {e}")))?
        .join()
        .unwrap_or_else(|_| {
            Err(esys_rs::error::Error::msg(
                "internal error of esys-rs: the deck thread stopped unexpectedly",
            ))
        })
}
