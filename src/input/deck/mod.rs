//! The deck front end: an ESyS-Particle Python deck, read and run without Python.
//!
//! `lexer` -> `parser` (-> `ast`) -> `interp` (a tree-walking evaluator for the Python subset
//! decks use) which calls into the `esys.lsm` surface described by [`crate::api`] and drives a
//! [`crate::sim::Simulation`].

pub mod ast;
pub mod interp;
pub mod lexer;
pub mod parser;
pub mod value;

use crate::error::{Result, Source};
use std::sync::Arc;

/// Parse a deck (or helper module) into statements.
pub fn parse(src: &Arc<Source>) -> Result<Vec<ast::Stmt>> {
    let toks = lexer::tokenize(src)?;
    parser::Parser::new(&toks, src).parse_module()
}
