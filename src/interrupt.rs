//! Ctrl-C and SIGTERM: a request to stop, honoured at the next safe point.
//!
//! The handler only sets a flag (the one thing a signal handler may safely do); the time loop
//! checks it between steps and the deck evaluator between statements and loop iterations, so a
//! run stops at a step boundary with every output series ending at the same complete step, its
//! files flushed and the run marked incomplete (`output::status`). A second signal of the same
//! kind is not caught again: it ends the process at once, as a user pressing Ctrl-C twice expects.

use std::sync::atomic::{AtomicI32, Ordering};
use std::sync::Arc;

/// The signal number received (0: none yet).
static RECEIVED: AtomicI32 = AtomicI32::new(0);

/// Install the handlers for SIGINT and SIGTERM (call once, early in `main`).
pub fn install() {
    for sig in [signal_hook::consts::SIGINT, signal_hook::consts::SIGTERM] {
        // A second delivery of `sig` after the flag is set terminates the process (default action
        // restored by signal-hook's `register_conditional_default`).
        let flag = Arc::new(std::sync::atomic::AtomicBool::new(false));
        let _ = signal_hook::flag::register_conditional_default(sig, flag.clone());
        let _ = signal_hook::flag::register(sig, flag.clone());
        // SAFETY: the closure only stores to an atomic, which is async-signal-safe.
        let _ = unsafe {
            signal_hook::low_level::register(sig, move || {
                RECEIVED.store(sig, Ordering::SeqCst);
            })
        };
    }
}

/// `Some("SIGINT")` or `Some("SIGTERM")` once such a signal arrived.
pub fn requested() -> Option<&'static str> {
    match RECEIVED.load(Ordering::Relaxed) {
        0 => None,
        s if s == signal_hook::consts::SIGINT => Some("SIGINT (Ctrl-C)"),
        s if s == signal_hook::consts::SIGTERM => Some("SIGTERM"),
        _ => Some("a signal"),
    }
}

/// Pretend a signal arrived (tests, and a deck evaluator that wants to stop the run).
pub fn request(sig: i32) {
    RECEIVED.store(sig, Ordering::SeqCst);
}
