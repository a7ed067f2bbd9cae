//! esys-fuzz: a mutation fuzzer for the `esys-rs` binary.
//!
//! It runs the real binary as a subprocess (so aborts, stack overflows and hangs are seen, not only
//! panics) on mutated inputs, each in a fresh folder with a time and a memory limit, classifies the
//! outcome ([`classify`]) and keeps one reproducer folder per crash class ([`store`]). libFuzzer
//! needs a nightly toolchain, which this project cannot install, hence a fuzzer of its own.
//!
//! ```text
//! cargo build --release
//! target/release/esys-fuzz --exe target/release/esys-rs --target check --seconds 60 --seed 1 \
//!     --out fuzz-out [--timeout-ms 5000] [--minimize] [--cmd "check {file}"]
//! ```
//!
//! Targets: `check` (every project deck through `esys-rs check`), `run` (the tiny decks of
//! `fuzz/seeds/run/` through `esys-rs run`), `geo` (a fixed deck reading a mutated `in.geo`) and
//! `case` (cross-checker case files: `esys-rs check CASE.toml` once `check` reads them, until then
//! `compare CASE.toml --codes esys-rs`). Each crash class is a folder `OUT/<outcome>/<n>/` with
//! `input/`, `cmd.txt`, `repro.sh`, `stderr.txt`, `outcome.txt` (and `backtrace.txt`, `minimal/`).
//! `tests/fuzz.rs` runs all four for a bounded time.

pub mod campaign;
pub mod classify;
pub mod corpus;
pub mod exec;
pub mod minimize;
pub mod mutate;
pub mod rng;
pub mod snapshot;
pub mod store;
pub mod target;
