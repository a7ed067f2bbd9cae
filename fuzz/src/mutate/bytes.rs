//! Byte-level mutators: what a lexer meets in a damaged or foreign file.

use super::Ctx;
use crate::rng::Rng;

/// Bytes that mean something to a lexer.
const SPECIAL: &[u8] = b"()[]{}\"'\\\n\r\t :,.=#%*+-0123456789eE\x00\xff";

const MULTIBYTE: &[&str] = &[
    "é", "€", "😀", "\u{200b}", "e\u{301}", "ﬁ", "中文", "\u{feff}",
];

pub fn flip_bit(rng: &mut Rng, d: &mut Vec<u8>, _: &Ctx) -> bool {
    if d.is_empty() {
        return false;
    }
    let i = rng.below(d.len());
    d[i] ^= 1 << rng.below(8);
    true
}

pub fn insert_byte(rng: &mut Rng, d: &mut Vec<u8>, _: &Ctx) -> bool {
    let i = rng.below(d.len() + 1);
    let b = if rng.chance(3, 4) {
        *rng.pick(SPECIAL)
    } else {
        rng.next_u64() as u8
    };
    d.insert(i, b);
    true
}

pub fn delete_bytes(rng: &mut Rng, d: &mut Vec<u8>, _: &Ctx) -> bool {
    if d.is_empty() {
        return false;
    }
    let i = rng.below(d.len());
    let n = (1 + rng.below(16)).min(d.len() - i);
    d.drain(i..i + n);
    true
}

pub fn truncate(rng: &mut Rng, d: &mut Vec<u8>, _: &Ctx) -> bool {
    if d.is_empty() {
        return false;
    }
    let at = rng.below(d.len());
    d.truncate(at);
    true
}

/// Bytes that are not UTF-8: a lone continuation byte, a cut multi-byte sequence, Latin-1.
pub fn non_utf8(rng: &mut Rng, d: &mut Vec<u8>, _: &Ctx) -> bool {
    let bad: &[&[u8]] = &[
        b"\xff",
        b"\x80",
        b"\xc3",
        b"\xe2\x82",
        b"\xe9t\xe9",
        b"\xed\xa0\x80",
    ];
    let i = rng.below(d.len() + 1);
    let b = rng.pick(bad);
    d.splice(i..i, b.iter().copied());
    true
}

/// A multi-byte character, often right before a stray character so the error message must point
/// just after it (error excerpts that slice by byte fall inside the character).
pub fn multibyte(rng: &mut Rng, d: &mut Vec<u8>, _: &Ctx) -> bool {
    let i = char_boundary_near(d, rng.below(d.len() + 1));
    let mut ins = rng.pick(MULTIBYTE).as_bytes().to_vec();
    if rng.chance(1, 2) {
        let stray: &[&[u8]] = &[b"$", b"?", b" (", b"\"", b" = ", b"\n"];
        let s = *rng.pick(stray);
        ins.extend_from_slice(s);
    }
    d.splice(i..i, ins);
    true
}

/// Step back to the start of a UTF-8 character, so an insertion keeps the text valid.
fn char_boundary_near(d: &[u8], mut i: usize) -> usize {
    while i > 0 && i < d.len() && (d[i] & 0xC0) == 0x80 {
        i -= 1;
    }
    i
}

/// CR/LF mixes: all CRLF, lone CRs, or one line's LF made CR.
pub fn line_endings(rng: &mut Rng, d: &mut Vec<u8>, _: &Ctx) -> bool {
    let lfs: Vec<usize> = (0..d.len()).filter(|&i| d[i] == b'\n').collect();
    if lfs.is_empty() {
        return false;
    }
    match rng.below(3) {
        0 => {
            let mut out = Vec::with_capacity(d.len() + lfs.len());
            for &b in d.iter() {
                if b == b'\n' {
                    out.push(b'\r');
                }
                out.push(b);
            }
            *d = out;
        }
        1 => d[*rng.pick(&lfs)] = b'\r',
        _ => d.insert(*rng.pick(&lfs), b'\r'),
    }
    true
}

/// Tabs for spaces in the indentation of a few lines (or a tab where none was).
pub fn tabs(rng: &mut Rng, d: &mut Vec<u8>, _: &Ctx) -> bool {
    let starts: Vec<usize> = std::iter::once(0)
        .chain((0..d.len()).filter(|&i| d[i] == b'\n').map(|i| i + 1))
        .filter(|&i| i < d.len())
        .collect();
    if starts.is_empty() {
        return false;
    }
    let s = *rng.pick(&starts);
    let spaces = d[s..].iter().take_while(|&&b| b == b' ').count();
    let n = if spaces >= 4 { 4 } else { spaces };
    d.splice(s..s + n, [b'\t']);
    true
}
