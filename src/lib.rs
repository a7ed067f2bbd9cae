//! esys-rs: ESyS-Particle decks and `.geo` files on a Rust DEM engine.
//!
//! Data flow: deck/.geo (`input`) -> `LsmMpi` calls bound through the `api` table -> `sim`
//! (the world: `model`, `neighbour`, `interactions`, `integrate`) -> time loop -> `output`
//! (ESyS savers and checkpoints, the energy budget, measurement planes) -> `analysis` (the
//! paper's measurements, the study) -> `crosscheck` (the same case in esys-rs, ESyS-Particle,
//! LIGGGHTS and YADE, and the comparison report; number-by-number diffs in the `esys-compare`
//! crate).

pub mod analysis;
pub mod api;
pub mod crosscheck;
pub mod error;
pub mod input;
pub mod integrate;
pub mod interactions;
pub mod interrupt;
pub mod math;
pub mod model;
pub mod neighbour;
pub mod output;
pub mod sim;

use std::path::Path;

/// Stack of the thread that evaluates a deck. The evaluator and parser recurse; their depth
/// limits (`RecursionError` at ~1,000 calls as CPython, parser nesting) are sized so the deepest
/// allowed evaluation fits in this with a wide margin, whatever the deck.
pub const DECK_STACK_BYTES: usize = 256 << 20;

/// Run (or, with `check_only`, parse and bind) a deck, as `esysparticle deck.py args` would.
/// On failure every output file the run wrote is removed again.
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
    let mut it = input::deck::interp::Interp::new(dir, argv);
    it.check_only = check_only;
    it.progress = progress && std::io::IsTerminal::is_terminal(&std::io::stderr());
    let r = it.run_main(src);
    if r.is_err() || check_only {
        for s in &it.sims {
            s.borrow_mut().discard_outputs();
        }
    }
    r
}
