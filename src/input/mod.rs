//! Inputs: `.geo` geometry files, Python decks, and the column packer that writes `.geo` files.

pub mod deck;
pub mod geo;
pub mod pack;
