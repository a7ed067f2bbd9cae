//! Line- and token-level mutators shared by every grammar: lines duplicated, deleted, swapped or
//! spliced in from another seed, and number tokens replaced with edge values.

use super::{values, Ctx};
use crate::rng::Rng;

/// The byte ranges of `d`'s lines, each with its newline.
pub fn line_spans(d: &[u8]) -> Vec<(usize, usize)> {
    let mut v = Vec::new();
    let mut s = 0;
    for (i, &b) in d.iter().enumerate() {
        if b == b'\n' {
            v.push((s, i + 1));
            s = i + 1;
        }
    }
    if s < d.len() {
        v.push((s, d.len()));
    }
    v
}

pub fn dup_line(rng: &mut Rng, d: &mut Vec<u8>, _: &Ctx) -> bool {
    let l = line_spans(d);
    if l.is_empty() {
        return false;
    }
    let (s, e) = *rng.pick(&l);
    let copy = d[s..e].to_vec();
    let times = if rng.chance(1, 8) {
        1 + rng.below(200)
    } else {
        1
    };
    for _ in 0..times {
        d.splice(e..e, copy.iter().copied());
    }
    true
}

pub fn delete_line(rng: &mut Rng, d: &mut Vec<u8>, _: &Ctx) -> bool {
    let l = line_spans(d);
    if l.is_empty() {
        return false;
    }
    let (s, e) = *rng.pick(&l);
    d.drain(s..e);
    true
}

pub fn swap_lines(rng: &mut Rng, d: &mut Vec<u8>, _: &Ctx) -> bool {
    let l = line_spans(d);
    if l.len() < 2 {
        return false;
    }
    let (a, b) = (rng.below(l.len()), rng.below(l.len()));
    let (a, b) = (a.min(b), a.max(b));
    if a == b {
        return false;
    }
    let (la, lb) = (l[a], l[b]);
    let mut out = d[..la.0].to_vec();
    out.extend_from_slice(&d[lb.0..lb.1]);
    out.extend_from_slice(&d[la.1..lb.0]);
    out.extend_from_slice(&d[la.0..la.1]);
    out.extend_from_slice(&d[lb.1..]);
    *d = out;
    true
}

/// A line of another seed, inserted at a random line.
pub fn splice_line(rng: &mut Rng, d: &mut Vec<u8>, ctx: &Ctx) -> bool {
    if ctx.donors.is_empty() {
        return false;
    }
    let donor = *rng.pick(ctx.donors);
    let dl = line_spans(donor);
    if dl.is_empty() {
        return false;
    }
    let (s, e) = *rng.pick(&dl);
    let mut line = donor[s..e].to_vec();
    if !line.ends_with(b"\n") {
        line.push(b'\n');
    }
    let at = insert_point(rng, d);
    d.splice(at..at, line);
    true
}

/// The start of a random line (or the end of the input).
pub fn insert_point(rng: &mut Rng, d: &[u8]) -> usize {
    let l = line_spans(d);
    if l.is_empty() || rng.chance(1, 10) {
        return d.len();
    }
    rng.pick(&l).0
}

/// The byte ranges of number tokens: a digit not inside an identifier, with its fraction and
/// exponent.
pub fn number_spans(d: &[u8]) -> Vec<(usize, usize)> {
    let mut v = Vec::new();
    let mut i = 0;
    while i < d.len() {
        let ident_before = i > 0 && (d[i - 1].is_ascii_alphanumeric() || d[i - 1] == b'_');
        if d[i].is_ascii_digit() && !ident_before {
            let s = i;
            while i < d.len()
                && (d[i].is_ascii_alphanumeric()
                    || d[i] == b'.'
                    || d[i] == b'_'
                    || ((d[i] == b'-' || d[i] == b'+') && matches!(d[i - 1], b'e' | b'E')))
            {
                i += 1;
            }
            v.push((s, i));
        } else {
            i += 1;
        }
    }
    v
}

/// Replace a number with an edge value of the input's language (guessed from its first bytes).
pub fn number(rng: &mut Rng, d: &mut Vec<u8>, _: &Ctx) -> bool {
    let spans = number_spans(d);
    if spans.is_empty() {
        return false;
    }
    let (s, e) = *rng.pick(&spans);
    let pool = if d.starts_with(b"LSMGeometry") {
        values::GEO_NUMBERS
    } else if looks_toml(d) {
        values::TOML_NUMBERS
    } else {
        values::DECK_NUMBERS
    };
    let v = rng.pick(pool).as_bytes().to_vec();
    d.splice(s..e, v);
    true
}

fn looks_toml(d: &[u8]) -> bool {
    d.windows(9).any(|w| w == b"[physics]") || d.windows(7).any(|w| w == b"name = ")
}
