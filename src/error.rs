//! Errors that point at the user's input.
//!
//! Every user-facing failure (bad `.geo`, bad deck, bad parameter, run-time blow-up) becomes an
//! [`Error`]; the ones tied to a place in a file carry a [`Span`] and print as
//! `file:line:col: error: message` followed by the source line and a caret, the form compilers use,
//! so editors and CI logs can jump to it.

use std::fmt;
use std::path::Path;
use std::sync::Arc;

/// A source file kept in memory so errors can quote it.
#[derive(Debug)]
pub struct Source {
    pub name: String,
    pub text: String,
}

impl Source {
    pub fn new(name: impl Into<String>, text: impl Into<String>) -> Arc<Source> {
        Arc::new(Source {
            name: name.into(),
            text: text.into(),
        })
    }

    pub fn read(path: &Path) -> std::result::Result<Arc<Source>, Error> {
        let text = std::fs::read_to_string(path).map_err(|e| Error::Io {
            path: path.display().to_string(),
            msg: io_reason(&e),
        })?;
        Ok(Source::new(path.display().to_string(), text))
    }

    /// The byte offset moved back to the start of the character it falls in (an offset inside a
    /// multi-byte UTF-8 character must not be used to slice the text).
    fn boundary(&self, offset: usize) -> usize {
        let mut o = offset.min(self.text.len());
        while !self.text.is_char_boundary(o) {
            o -= 1;
        }
        o
    }

    /// 1-based line and column (in characters) of a byte offset.
    pub fn line_col(&self, offset: usize) -> (usize, usize) {
        let offset = self.boundary(offset);
        let before = &self.text[..offset];
        let line = before.matches('\n').count() + 1;
        let line_start = before.rfind('\n').map(|i| i + 1).unwrap_or(0);
        let col = before[line_start..].chars().count() + 1;
        (line, col)
    }

    fn line_text(&self, offset: usize) -> &str {
        let offset = self.boundary(offset);
        let start = self.text[..offset].rfind('\n').map(|i| i + 1).unwrap_or(0);
        let end = self.text[offset..]
            .find('\n')
            .map(|i| offset + i)
            .unwrap_or(self.text.len());
        self.text[start..end].trim_end_matches('\r')
    }
}

/// A byte range in a [`Source`].
#[derive(Debug, Clone)]
pub struct Span {
    pub src: Arc<Source>,
    pub start: usize,
    pub end: usize,
}

impl Span {
    /// Offsets are snapped back to character boundaries (a caller's offset inside a multi-byte
    /// UTF-8 character must never reach a slice).
    pub fn new(src: &Arc<Source>, start: usize, end: usize) -> Span {
        let start = src.boundary(start);
        Span {
            src: src.clone(),
            start,
            end: src.boundary(end).max(start),
        }
    }

    /// `file:line:col`
    pub fn location(&self) -> String {
        let (l, c) = self.src.line_col(self.start);
        format!("{}:{}:{}", self.src.name, l, c)
    }

    /// The source line and a caret under the spanned text.
    pub fn excerpt(&self) -> String {
        let (line, col) = self.src.line_col(self.start);
        let text = self.src.line_text(self.start);
        let (a, b) = (self.src.boundary(self.start), self.src.boundary(self.end));
        let width = self.src.text[a..b.max(a)]
            .split('\n')
            .next()
            .map(|s| s.chars().count())
            .unwrap_or(1)
            .max(1);
        let gutter = line.to_string().len();
        let pad: String = text
            .chars()
            .take(col - 1)
            .map(|c| if c == '\t' { '\t' } else { ' ' })
            .collect();
        format!(
            "{:g$} |\n{} | {}\n{:g$} | {}{}",
            "",
            line,
            text,
            "",
            pad,
            "^".repeat(width),
            g = gutter
        )
    }
}

#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// A mistake at a place in an input file.
    #[error("{}: error: {msg}\n{}", span.location(), span.excerpt())]
    At { span: Span, msg: String },
    /// A file that cannot be read or written.
    #[error("error: cannot open '{path}': {msg}")]
    Io { path: String, msg: String },
    /// A file that cannot be written in full (disk full, quota, I/O error).
    #[error("error: cannot write '{path}': {msg}")]
    Write { path: String, msg: String },
    /// A run that had to stop (blow-up, NaN, ...); nothing half-written is left behind.
    #[error("error: run stopped at time step {step}: {msg}")]
    Run { step: u64, msg: String },
    /// Ctrl-C or SIGTERM: the run stopped between steps; its outputs end at `step` (`None`: no
    /// time step had been taken).
    #[error("error: interrupted by {signal}{}", interrupted_at(*.step))]
    Interrupted { step: Option<u64>, signal: String },
    /// Anything else the user did that cannot be placed in a file.
    #[error("error: {0}")]
    Msg(String),
}

impl Error {
    pub fn at(span: &Span, msg: impl Into<String>) -> Error {
        Error::At {
            span: span.clone(),
            msg: msg.into(),
        }
    }
    pub fn msg(m: impl Into<String>) -> Error {
        Error::Msg(m.into())
    }
    pub fn write(path: &Path, e: &std::io::Error) -> Error {
        Error::Write {
            path: path.display().to_string(),
            msg: io_reason(e),
        }
    }
    pub fn io(path: &Path, e: &std::io::Error) -> Error {
        Error::Io {
            path: path.display().to_string(),
            msg: io_reason(e),
        }
    }
}

fn interrupted_at(step: Option<u64>) -> String {
    let file = crate::output::status::STATUS_FILE;
    match step {
        Some(t) => format!(
            " after time step {t}: the outputs end at that step and the run is marked incomplete ({file})"
        ),
        None => format!(" before any time step; the run is marked incomplete ({file})"),
    }
}

/// The OS reason without Rust's "(os error N)" suffix.
fn io_reason(e: &std::io::Error) -> String {
    match e.kind() {
        std::io::ErrorKind::NotFound => "no such file or directory".into(),
        std::io::ErrorKind::PermissionDenied => "permission denied".into(),
        _ => {
            let s = e.to_string();
            match s.find(" (os error") {
                Some(i) => s[..i].to_string(),
                None => s,
            }
        }
    }
}

pub type Result<T> = std::result::Result<T, Error>;

/// Helper for messages: `'x'`.
pub fn quoted(s: &str) -> String {
    format!("'{s}'")
}

impl fmt::Display for Source {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.name)
    }
}
