//! Inputs: `.geo` geometry files and Python decks.

pub mod deck;
pub mod geo;
