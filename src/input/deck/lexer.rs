//! Deck lexer: Python source text -> tokens with byte spans, including INDENT/DEDENT.
//!
//! Token shapes (names, numbers, strings, operators) are recognised with nom 8; the layout rules
//! are Python's (lexical analysis chapter of the language reference): physical lines join inside
//! brackets and after a backslash, blank and comment-only lines carry no layout, and indentation is
//! measured with tabs advancing to the next multiple of 8 — Python 2's rule, which legacy ESyS decks
//! that mix tabs and spaces rely on.

use super::limits::{MAX_BRACKET_DEPTH, MAX_INDENT_LEVELS};
use crate::error::{Error, Result, Source};
use nom::branch::alt;
use nom::bytes::complete::{tag, take_while, take_while1};
use nom::character::complete::{char, digit1, one_of};
use nom::combinator::{opt, recognize};
use nom::{IResult, Parser};
use std::sync::Arc;

#[derive(Debug, Clone, PartialEq)]
pub enum Tok {
    Name(String),
    Int(i64),
    Float(f64),
    Str(String),
    Op(&'static str),
    Newline,
    Indent,
    Dedent,
    Eof,
}

#[derive(Debug, Clone)]
pub struct Token {
    pub tok: Tok,
    pub start: usize,
    pub end: usize,
}

/// Operators, longest first so that `**=` wins over `**` and `*`.
const OPS: &[&str] = &[
    "**=", "//=", ">>=", "<<=", "...", "**", "//", "==", "!=", "<=", ">=", "<>", "+=", "-=", "*=",
    "/=", "%=", "&=", "|=", "^=", "->", "<<", ">>", "+", "-", "*", "/", "%", "<", ">", "=", "(",
    ")", "[", "]", "{", "}", ",", ":", ".", ";", "@", "&", "|", "^", "~",
];

fn name(i: &str) -> IResult<&str, &str> {
    recognize((
        take_while1(|c: char| c.is_alphabetic() || c == '_'),
        take_while(|c: char| c.is_alphanumeric() || c == '_'),
    ))
    .parse(i)
}

/// A decimal float: `1.5`, `.5`, `1.`, `1e-3`, `1.5E+2`.
fn float_lit(i: &str) -> IResult<&str, &str> {
    let exponent = || (one_of("eE"), opt(one_of("+-")), digit1);
    alt((
        recognize((digit1, char('.'), opt(digit1), opt(exponent()))),
        recognize((char('.'), digit1, opt(exponent()))),
        recognize((digit1, exponent())),
    ))
    .parse(i)
}

fn int_lit(i: &str) -> IResult<&str, &str> {
    alt((
        recognize((tag("0x"), take_while1(|c: char| c.is_ascii_hexdigit()))),
        recognize((tag("0X"), take_while1(|c: char| c.is_ascii_hexdigit()))),
        digit1,
    ))
    .parse(i)
}

fn operator(i: &str) -> IResult<&str, &'static str> {
    for op in OPS {
        if let Some(rest) = i.strip_prefix(op) {
            return Ok((rest, op));
        }
    }
    Err(nom::Err::Error(nom::error::Error::new(
        i,
        nom::error::ErrorKind::Tag,
    )))
}

pub fn tokenize(src: &Arc<Source>) -> Result<Vec<Token>> {
    let text = src.text.as_str();
    let err = |at: usize, end: usize, msg: String| Error::at(&super::span(src, at, end), msg);
    let mut toks: Vec<Token> = Vec::new();
    let mut indents: Vec<usize> = vec![0];
    let mut depth = 0usize; // bracket nesting
    let mut pos = 0usize;
    let mut at_line_start = true;
    while pos < text.len() {
        if at_line_start && depth == 0 {
            // Measure indentation of this logical line.
            let mut col = 0usize;
            let mut p = pos;
            while p < text.len() {
                match text.as_bytes()[p] {
                    b' ' => col += 1,
                    b'\t' => col = (col / 8 + 1) * 8,
                    b'\x0c' => col = 0,
                    _ => break,
                }
                p += 1;
            }
            let rest = &text[p..];
            if rest.is_empty() {
                break;
            }
            let c = rest.as_bytes()[0];
            if c == b'#' || c == b'\n' || c == b'\r' {
                // blank or comment-only line: no layout
                let nl = rest.find('\n').map(|k| p + k + 1).unwrap_or(text.len());
                pos = nl;
                continue;
            }
            if c == b'\\' && rest[1..].starts_with('\n') {
                pos = p + 2;
                continue;
            }
            let top = *indents.last().unwrap();
            if col > top {
                if indents.len() > MAX_INDENT_LEVELS {
                    // CPython's tokenizer stops at 100 levels (MAXINDENT) with this message
                    return Err(err(
                        p,
                        p + 1,
                        format!("too many levels of indentation (esys-rs and CPython allow {MAX_INDENT_LEVELS})"),
                    ));
                }
                indents.push(col);
                toks.push(Token {
                    tok: Tok::Indent,
                    start: p,
                    end: p,
                });
            } else {
                while col < *indents.last().unwrap() {
                    indents.pop();
                    toks.push(Token {
                        tok: Tok::Dedent,
                        start: p,
                        end: p,
                    });
                }
                if col != *indents.last().unwrap() {
                    return Err(err(
                        p,
                        p + 1,
                        "unindent does not match any outer indentation level".into(),
                    ));
                }
            }
            pos = p;
            at_line_start = false;
            continue;
        }
        let rest = &text[pos..];
        let c = rest.chars().next().unwrap();
        match c {
            ' ' | '\t' | '\x0c' | '\r' => {
                pos += 1;
            }
            '#' => {
                pos += rest.find('\n').unwrap_or(rest.len());
            }
            '\n' => {
                if depth == 0 {
                    let last_is_nl =
                        matches!(toks.last().map(|t| &t.tok), Some(Tok::Newline) | None);
                    if !last_is_nl {
                        toks.push(Token {
                            tok: Tok::Newline,
                            start: pos,
                            end: pos + 1,
                        });
                    }
                    at_line_start = true;
                }
                pos += 1;
            }
            '\\' => {
                if rest[1..].starts_with('\n') {
                    pos += 2;
                } else if rest[1..].starts_with("\r\n") {
                    pos += 3;
                } else {
                    return Err(err(
                        pos,
                        pos + 1,
                        "unexpected character '\\' after line continuation".into(),
                    ));
                }
            }
            _ => {
                // string literal, possibly prefixed
                if let Some((len, s)) =
                    string_literal(rest).map_err(|(o, m)| err(pos + o, pos + o + 1, m))?
                {
                    toks.push(Token {
                        tok: Tok::Str(s),
                        start: pos,
                        end: pos + len,
                    });
                    pos += len;
                    continue;
                }
                if c.is_ascii_digit()
                    || (c == '.' && rest[1..].starts_with(|d: char| d.is_ascii_digit()))
                {
                    if let Ok((r, f)) = float_lit(rest) {
                        let v: f64 = f.parse().map_err(|_| {
                            err(pos, pos + f.len(), format!("invalid number '{f}'"))
                        })?;
                        let len = rest.len() - r.len();
                        toks.push(Token {
                            tok: Tok::Float(v),
                            start: pos,
                            end: pos + len,
                        });
                        pos += len;
                        continue;
                    }
                    let (r, s) = int_lit(rest).expect("a digit starts an integer");
                    let mut len = rest.len() - r.len();
                    // Python 2 long suffix
                    if r.starts_with(['L', 'l']) {
                        len += 1;
                    }
                    let v =
                        if let Some(h) = s.strip_prefix("0x").or_else(|| s.strip_prefix("0X")) {
                            i64::from_str_radix(h, 16)
                        } else {
                            s.parse::<i64>()
                        }
                        .map_err(|_| {
                            err(
                                pos,
                                pos + len,
                                format!("integer literal '{s}' is too large"),
                            )
                        })?;
                    toks.push(Token {
                        tok: Tok::Int(v),
                        start: pos,
                        end: pos + len,
                    });
                    pos += len;
                    continue;
                }
                if let Ok((r, n)) = name(rest) {
                    let len = rest.len() - r.len();
                    toks.push(Token {
                        tok: Tok::Name(n.to_string()),
                        start: pos,
                        end: pos + len,
                    });
                    pos += len;
                    continue;
                }
                if let Ok((r, op)) = operator(rest) {
                    match op {
                        "(" | "[" | "{" => {
                            // CPython's tokenizer refuses more than 200 (MAXLEVEL); the parser
                            // recurses once per bracket, so this also bounds its stack
                            if depth >= MAX_BRACKET_DEPTH {
                                return Err(err(
                                    pos,
                                    pos + 1,
                                    format!("too many nested parentheses (esys-rs and CPython allow {MAX_BRACKET_DEPTH})"),
                                ));
                            }
                            depth += 1
                        }
                        ")" | "]" | "}" => {
                            if depth == 0 {
                                return Err(err(pos, pos + 1, format!("unmatched '{op}'")));
                            }
                            depth -= 1
                        }
                        _ => {}
                    }
                    let len = rest.len() - r.len();
                    toks.push(Token {
                        tok: Tok::Op(op),
                        start: pos,
                        end: pos + len,
                    });
                    pos += len;
                    continue;
                }
                return Err(err(
                    pos,
                    pos + c.len_utf8(),
                    format!("unexpected character '{c}'"),
                ));
            }
        }
    }
    if depth > 0 {
        let open = toks
            .iter()
            .rev()
            .scan(0i32, |d, t| {
                match t.tok {
                    Tok::Op(")" | "]" | "}") => *d += 1,
                    Tok::Op("(" | "[" | "{") => *d -= 1,
                    _ => {}
                }
                Some((*d, t.start))
            })
            .find(|(d, _)| *d < 0)
            .map(|(_, s)| s)
            .unwrap_or(0);
        return Err(err(open, open + 1, "this bracket is never closed".into()));
    }
    let end = text.len();
    if !matches!(toks.last().map(|t| &t.tok), Some(Tok::Newline) | None) {
        toks.push(Token {
            tok: Tok::Newline,
            start: end,
            end,
        });
    }
    while indents.len() > 1 {
        indents.pop();
        toks.push(Token {
            tok: Tok::Dedent,
            start: end,
            end,
        });
    }
    toks.push(Token {
        tok: Tok::Eof,
        start: end,
        end,
    });
    Ok(toks)
}

/// A string literal at the start of `s` (with optional r/u/b prefix): (length in bytes, value).
/// Errors are (offset, message).
fn string_literal(s: &str) -> std::result::Result<Option<(usize, String)>, (usize, String)> {
    let mut prefix_len = 0;
    let mut raw = false;
    for (k, ch) in s.char_indices() {
        match ch {
            'r' | 'R' => raw = true,
            'u' | 'U' | 'b' | 'B' => {}
            'f' | 'F' => {
                if s[k + 1..].starts_with(['"', '\'']) {
                    return Err((
                        0,
                        "f-strings are not supported in decks; use '%' formatting or str.format"
                            .into(),
                    ));
                }
                return Ok(None);
            }
            '"' | '\'' => {
                prefix_len = k;
                break;
            }
            _ => return Ok(None),
        }
        if k >= 2 {
            return Ok(None);
        }
    }
    let body = &s[prefix_len..];
    let q = body.chars().next().unwrap();
    let triple: String = std::iter::repeat_n(q, 3).collect();
    let (delim, start) = if body.starts_with(&triple) {
        (triple.as_str(), 3)
    } else {
        (&body[..1], 1)
    };
    let mut out = String::new();
    let mut chars = body[start..].char_indices();
    while let Some((k, ch)) = chars.next() {
        if body[start + k..].starts_with(delim) {
            return Ok(Some((prefix_len + start + k + delim.len(), out)));
        }
        match ch {
            '\n' if delim.len() == 1 => {
                return Err((
                    prefix_len,
                    "string literal is not terminated before the end of the line".into(),
                ))
            }
            '\\' => {
                let Some((_, e)) = chars.next() else { break };
                if raw {
                    out.push('\\');
                    out.push(e);
                    continue;
                }
                match e {
                    'n' => out.push('\n'),
                    't' => out.push('\t'),
                    'r' => out.push('\r'),
                    '0' => out.push('\0'),
                    '\\' => out.push('\\'),
                    '\'' => out.push('\''),
                    '"' => out.push('"'),
                    '\n' => {}
                    other => {
                        out.push('\\');
                        out.push(other)
                    }
                }
            }
            _ => out.push(ch),
        }
    }
    Err((prefix_len, "string literal is never terminated".into()))
}
