//! esys-fuzz: a mutation fuzzer for the `esys-rs` binary.
//!
//! It runs the real binary as a subprocess (so aborts, stack overflows and hangs are seen, not only
//! panics) on mutated inputs, each in a fresh folder with a time and a memory limit, classifies the
//! outcome ([`classify`]) and keeps one reproducer folder per crash class ([`store`]). libFuzzer
//! needs a nightly toolchain, which this project cannot install, hence a fuzzer of its own.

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
