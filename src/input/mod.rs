//! Inputs: `.geo` geometry files, Python decks, restart checkpoints (`loadCheckPoint`), and the
//! column packer that writes `.geo` files.

pub mod deck;
pub mod geo;
pub mod pack;
pub mod restart;
