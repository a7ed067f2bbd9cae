//! The deck front end: an ESyS-Particle Python deck, read and run without Python.
//!
//! `lexer` -> `parser` (-> `ast`) -> `interp` (a tree-walking evaluator for the Python subset
//! decks use) which calls into the `esys.lsm` surface described by [`crate::api`] and drives a
//! [`crate::sim::Simulation`].

pub mod arith;
pub mod ast;
pub mod dryfs;
pub mod interp;
pub mod lexer;
pub mod limits;
pub mod parser;
pub mod repr;
pub mod value;

use crate::error::{Result, Source, Span};
use std::sync::Arc;

/// Parse a deck (or helper module) into statements.
pub fn parse(src: &Arc<Source>) -> Result<Vec<ast::Stmt>> {
    let toks = lexer::tokenize(src)?;
    parser::Parser::new(&toks, src).parse_module()
}

/// A span of `src` whose ends lie on character boundaries ([`Span::new`] snaps them), so an
/// error at a byte offset inside a multi-byte character (a one-byte caret under `é`) can be
/// quoted without slicing the character apart.
pub fn span(src: &Arc<Source>, start: usize, end: usize) -> Span {
    Span::new(src, start, end)
}
