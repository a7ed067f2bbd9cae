//! Outputs: field savers and checkpoints in ESyS's formats (with ESyS's number formatting), and
//! the esys-rs extensions: the energy budget and the measurement planes.

pub mod checkpoint;
pub mod energy;
pub mod flux;
pub mod fmt;
pub mod savers;
pub mod status;
