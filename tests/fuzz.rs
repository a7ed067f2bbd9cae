//! Fuzzing acceptance (issue 8, item 6): each target of `esys-fuzz` runs for a bounded time
//! against the esys-rs binary of this build, half of it with a fixed seed and half with one that
//! varies from run to run (printed, so a failure can be replayed with `esys-fuzz --seed`), and
//! must find no panic, abort, hang or file left behind. `ESYS_FUZZ_SECONDS` sets the time per
//! target (default 40). Reproducer folders land in the test's temporary target folder.
//!
//! The per-input limit is generous (10 s, and `check` has an evaluation budget of its own) so that
//! a loaded machine does not turn a slow input into a hang.

use esys_fuzz::campaign::{self, Budget, Config, Stats};
use esys_fuzz::exec::Limits;
use esys_fuzz::target::{Kind, Target};
use std::path::PathBuf;
use std::sync::Mutex;
use std::time::Duration;

/// One campaign at a time: the tests run on threads, and parallel fuzzers would crowd the
/// machine into false hangs.
static ONE_AT_A_TIME: Mutex<()> = Mutex::new(());

fn seconds() -> u64 {
    std::env::var("ESYS_FUZZ_SECONDS")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(40)
}

fn campaign(kind: Kind, seed: u64, secs: u64) -> Stats {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let exe = PathBuf::from(env!("CARGO_BIN_EXE_esys-rs"));
    let out = PathBuf::from(env!("CARGO_TARGET_TMPDIR"))
        .join("fuzz")
        .join(format!("{}-{seed}", kind.name()));
    let cfg = Config {
        target: Target::new(kind, &root, &exe),
        exe,
        budget: Budget::Seconds(secs),
        seed,
        out: Some(out),
        limits: Limits {
            timeout: Duration::from_secs(10),
            grace: Duration::from_secs(5),
            ..Limits::default()
        },
        minimize: false,
        progress: false,
    };
    campaign::run(&cfg).expect("fuzz campaign")
}

fn fuzz(kind: Kind) {
    let _one = ONE_AT_A_TIME.lock().unwrap_or_else(|e| e.into_inner());
    let half = seconds().div_ceil(2);
    let varying = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map_or(0, |d| d.as_secs());
    let mut failures = Vec::new();
    for seed in [1, varying] {
        let s = campaign(kind, seed, half);
        println!("{} seed {seed}:\n{}", kind.name(), s.report());
        for (sig, c) in s.failure_classes() {
            let at = c
                .folder
                .as_ref()
                .map_or("-".into(), |p| p.display().to_string());
            failures.push(format!(
                "seed {seed}: [{}x] {sig}\n    {}\n    {at}",
                c.hits, c.detail
            ));
        }
    }
    assert!(
        failures.is_empty(),
        "{}: {} crash class(es):\n{}",
        kind.name(),
        failures.len(),
        failures.join("\n")
    );
}

#[test]
fn fuzz_check() {
    fuzz(Kind::Check);
}

#[test]
fn fuzz_geo() {
    fuzz(Kind::Geo);
}

#[test]
fn fuzz_case() {
    fuzz(Kind::Case);
}

#[test]
fn fuzz_run() {
    fuzz(Kind::Run);
}
