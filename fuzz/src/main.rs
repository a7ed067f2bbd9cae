//! The `esys-fuzz` command: one campaign against one target, counts by outcome on stdout and a
//! reproducer folder per crash class in `--out`.

use clap::Parser;
use esys_fuzz::campaign::{self, Budget, Config};
use esys_fuzz::exec::Limits;
use esys_fuzz::target::{Kind, Target};
use std::path::PathBuf;
use std::process::ExitCode;
use std::time::Duration;

#[derive(Parser)]
#[command(name = "esys-fuzz", about = "Mutation fuzzer for the esys-rs binary")]
struct Cli {
    /// The esys-rs binary.
    #[arg(long)]
    exe: PathBuf,
    /// check (decks through `check`), run (tiny decks through `run`), geo (the .geo reader) or
    /// case (cross-checker case files).
    #[arg(long)]
    target: String,
    /// Number of mutants (or use --seconds).
    #[arg(long, conflicts_with = "seconds")]
    iterations: Option<u64>,
    /// Wall-clock budget in seconds.
    #[arg(long)]
    seconds: Option<u64>,
    /// The campaign's seed: the same seed makes the same mutants.
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// Reproducer folders go to OUT/<outcome>/<n>/.
    #[arg(long)]
    out: PathBuf,
    /// Time limit per input (ms).
    #[arg(long, default_value_t = 5000)]
    timeout_ms: u64,
    /// Address-space limit per run (MiB).
    #[arg(long, default_value_t = 4096)]
    mem_mib: u64,
    /// The command line after the binary, `{file}` for the mutated file (default per target).
    #[arg(long)]
    cmd: Option<String>,
    /// The repository root holding the seed decks (default: this crate's parent).
    #[arg(long)]
    root: Option<PathBuf>,
    /// Shrink each new crash's input line by line (written to <folder>/minimal/).
    #[arg(long)]
    minimize: bool,
    #[arg(long)]
    quiet: bool,
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let Some(kind) = Kind::parse(&cli.target) else {
        eprintln!(
            "esys-fuzz: error: unknown target '{}' (check, run, geo, case)",
            cli.target
        );
        return ExitCode::from(2);
    };
    let root = cli
        .root
        .clone()
        .unwrap_or_else(|| PathBuf::from(env!("CARGO_MANIFEST_DIR")).join(".."));
    let mut target = Target::new(kind, &root, &cli.exe);
    if let Some(c) = &cli.cmd {
        target = target.with_cmd(c);
    }
    let budget = match (cli.iterations, cli.seconds) {
        (Some(n), _) => Budget::Iterations(n),
        (None, Some(s)) => Budget::Seconds(s),
        (None, None) => Budget::Iterations(1000),
    };
    let cfg = Config {
        exe: cli.exe.clone(),
        target,
        budget,
        seed: cli.seed,
        out: Some(cli.out.clone()),
        limits: Limits {
            timeout: Duration::from_millis(cli.timeout_ms),
            mem_bytes: cli.mem_mib << 20,
            ..Limits::default()
        },
        minimize: cli.minimize,
        progress: !cli.quiet,
    };
    match campaign::run(&cfg) {
        Ok(stats) => {
            println!("target: {} ({})", kind.name(), stats.command);
            print!("{}", stats.report());
            let _ = std::fs::create_dir_all(&cli.out);
            let _ = std::fs::write(cli.out.join("summary.txt"), stats.report());
            if stats.failures() > 0 {
                ExitCode::from(1)
            } else {
                ExitCode::SUCCESS
            }
        }
        Err(e) => {
            eprintln!("esys-fuzz: error: {e}");
            ExitCode::from(2)
        }
    }
}
