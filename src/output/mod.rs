//! Outputs in ESyS's formats: field savers and checkpoints, with ESyS's number formatting.

pub mod checkpoint;
pub mod fmt;
pub mod savers;
