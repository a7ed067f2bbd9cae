//! Analysis of runs (the paper's measurements) and the parametric study: run outputs -> CSV,
//! SVG plots and summaries.

pub mod column;
pub mod laws;
pub mod rundir;
pub mod study;
pub mod svg;
