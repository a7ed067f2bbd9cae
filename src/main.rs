//! The `esys-rs` command: `run DECK [ARGS]`, `check DECK`.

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
    /// Parse and bind the deck without running time steps; report errors with file:line:col.
    Check {
        deck: PathBuf,
        #[arg(trailing_var_arg = true, allow_hyphen_values = true)]
        args: Vec<String>,
    },
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let (deck, args, check, threads, quiet) = match cli.cmd {
        Cmd::Run {
            deck,
            threads,
            quiet,
            args,
        } => (deck, args, false, threads, quiet),
        Cmd::Check { deck, args } => (deck, args, true, None, true),
    };
    if let Some(n) = threads {
        if let Err(e) = rayon::ThreadPoolBuilder::new()
            .num_threads(n.max(1))
            .build_global()
        {
            eprintln!("esys-rs: error: cannot start {n} threads: {e}");
            return ExitCode::from(2);
        }
    }
    match esys_rs::run_deck(&deck, args, check, !quiet) {
        Ok(0) => ExitCode::SUCCESS,
        Ok(c) => ExitCode::from(c.clamp(1, 255) as u8),
        Err(e) => {
            eprintln!("{e}");
            ExitCode::from(1)
        }
    }
}
