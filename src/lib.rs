//! esys-rs: ESyS-Particle decks and `.geo` files on a Rust DEM engine.
//!
//! Data flow: deck/.geo (`input`) -> `esys.lsm` bindings (`lsm`: one table row per class and
//! method, shared by every front end) -> `sim`
//! (the world: `model`, `neighbour`, `interactions`, `integrate`) -> time loop -> `output`
//! (ESyS savers and checkpoints, the energy budget, measurement planes) -> `analysis` (the
//! paper's measurements, the study) -> `crosscheck` (the same case in esys-rs, ESyS-Particle,
//! LIGGGHTS and YADE, and the comparison report; number-by-number diffs in the `esys-compare`
//! crate).

pub mod analysis;
pub mod census;
pub mod crosscheck;
pub mod error;
pub mod input;
pub mod integrate;
pub mod interactions;
pub mod interrupt;
pub mod lsm;
pub mod math;
pub mod model;
pub mod neighbour;
pub mod output;
pub mod rng;
pub mod sim;

use std::path::Path;

/// Stack of the thread that evaluates a deck. The evaluator and parser recurse; their depth
/// limits (`RecursionError` at ~1,000 calls as CPython, parser nesting) are sized so the deepest
/// allowed evaluation fits in this with a wide margin, whatever the deck.
pub const DECK_STACK_BYTES: usize = 256 << 20;

/// Run (or, with `check_only`, parse and bind) a deck, as `esysparticle deck.py args` would.
///
/// Data safety (the user's files are never lost):
/// - `check` creates, truncates and deletes nothing (the simulations run dry);
/// - a failed `run()` removes the files it created itself; files of `run()` calls that completed
///   stay, whatever fails later;
/// - `run` keeps `esys-rs.status` in the output folder (`output::status`): `running`, then
///   `complete`, or `incomplete: why` when Ctrl-C/SIGTERM stopped it (its outputs are then kept,
///   flushed, ending at the last complete step) or an error came after completed outputs;
/// - a panic (a bug of esys-rs) is reported as an internal error and cleaned up like a failure.
pub fn run_deck(
    deck: &Path,
    args: Vec<String>,
    check_only: bool,
    progress: bool,
) -> error::Result<i32> {
    let src = error::Source::read(deck)?;
    let dir = deck
        .parent()
        .map(|p| p.to_path_buf())
        .filter(|p| !p.as_os_str().is_empty())
        .unwrap_or_else(|| ".".into());
    let mut argv = vec![deck.display().to_string()];
    argv.extend(args);
    let out_dir = std::env::current_dir().unwrap_or_else(|_| ".".into());
    let status = if check_only {
        None
    } else {
        Some(RunLedger::begin(&out_dir, &argv)?)
    };
    let mut it = input::deck::interp::Interp::new(dir, argv);
    it.check_only = check_only;
    it.progress = progress && std::io::IsTerminal::is_terminal(&std::io::stderr());
    let r = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| it.run_main(src)))
        .unwrap_or_else(|payload| {
            let at = it
                .last_location()
                .unwrap_or_else(|| deck.display().to_string());
            Err(internal_error(
                &format!("the deck (last call or loop at {at})"),
                payload,
            ))
        });
    let sims = it.sims.clone();
    match (r, status) {
        // check: the simulations ran dry and `open()` wrote into memory; nothing to undo
        (r, None) => r,
        (Ok(code), Some(st)) => {
            st.complete()?;
            Ok(code)
        }
        (Err(e), Some(st)) => {
            if let Some(signal) = interrupt::requested() {
                return Err(stop_interrupted(&sims, &st, signal, e));
            }
            for s in &sims {
                s.sim.borrow_mut().discard_outputs();
            }
            let kept = sims.iter().any(|s| !s.sim.borrow().kept.is_empty());
            if !kept {
                // files the deck opened for writing before any LsmMpi existed
                output::remove_created(&it.created_early);
            }
            st.failed(kept, &e)?;
            Err(e)
        }
    }
}

type SimRef = std::rc::Rc<lsm::LsmMpi>;

/// Ctrl-C/SIGTERM: every simulation writes what it has up to its last complete step, and the
/// run is marked incomplete.
fn stop_interrupted(
    sims: &[SimRef],
    st: &RunLedger,
    signal: &str,
    e: error::Error,
) -> error::Error {
    let mut step = None;
    for s in sims {
        let mut s = s.sim.borrow_mut();
        if let Err(w) = s.finish_interrupted() {
            eprintln!("{w}");
        }
        step = Some(s.t.max(0) as u64);
    }
    let why = match step {
        Some(t) => format!("interrupted by {signal} after time step {t}"),
        None => format!("interrupted by {signal} before any time step"),
    };
    if let Err(w) = st.status.incomplete(&why) {
        eprintln!("esys-rs: error: {w}");
    }
    match e {
        error::Error::Interrupted { .. } => e,
        _ => error::Error::Interrupted {
            step,
            signal: signal.to_string(),
        },
    }
}

/// The status file of one `run`, and whether the folder had one before (a previous run's).
struct RunLedger {
    status: output::status::RunStatus,
    existed: bool,
}

impl RunLedger {
    fn begin(dir: &Path, argv: &[String]) -> error::Result<RunLedger> {
        let existed = dir.join(output::status::STATUS_FILE).exists();
        let detail = format!(
            "esys-rs {} run {}",
            env!("CARGO_PKG_VERSION"),
            argv.join(" ")
        );
        let status = output::status::RunStatus::begin(dir, &detail).map_err(error::Error::msg)?;
        Ok(RunLedger { status, existed })
    }

    fn complete(&self) -> error::Result<()> {
        self.status.complete().map_err(error::Error::msg)
    }

    /// A failed run: with outputs of completed `run()` calls kept, or over a previous run's
    /// status, the folder says incomplete; a failure that leaves nothing takes its file away.
    fn failed(&self, kept: bool, e: &error::Error) -> error::Result<()> {
        if kept || self.existed {
            let first = e.to_string();
            let first = first.lines().next().unwrap_or("");
            let why = if kept {
                format!("failed after completed run() outputs were written: {first}")
            } else {
                format!("the last run in this folder failed: {first}")
            };
            self.status.incomplete(&why).map_err(error::Error::msg)
        } else {
            let _ = std::fs::remove_file(self.status.path());
            Ok(())
        }
    }
}

/// A panic is a bug of esys-rs, not of the deck: say so, with what was being run.
pub fn internal_error(what: &str, payload: Box<dyn std::any::Any + Send>) -> error::Error {
    let msg = payload
        .downcast_ref::<String>()
        .cloned()
        .or_else(|| payload.downcast_ref::<&str>().map(|s| s.to_string()))
        .unwrap_or_else(|| "unknown panic".into());
    let place = last_panic_location().unwrap_or_default();
    error::Error::msg(format!(
        "internal error of esys-rs while running {what}: {msg}{place}; this is a bug, please report it with the input"
    ))
}

static PANIC_LOCATION: std::sync::Mutex<Option<String>> = std::sync::Mutex::new(None);

/// Replace the default panic message (a raw "thread panicked at src/...") by a record of where
/// it happened, for [`internal_error`]'s message; call once in `main`.
pub fn install_panic_hook() {
    std::panic::set_hook(Box::new(|info| {
        let loc = info
            .location()
            .map(|l| format!(" (at {}:{})", l.file(), l.line()))
            .unwrap_or_default();
        if let Ok(mut g) = PANIC_LOCATION.lock() {
            *g = Some(loc);
        }
    }));
}

fn last_panic_location() -> Option<String> {
    PANIC_LOCATION.lock().ok().and_then(|mut g| g.take())
}
