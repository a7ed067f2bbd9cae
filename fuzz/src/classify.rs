//! The outcome of one run and its crash signature (what makes two crashes one class).

use crate::exec::{Ending, RunResult};

#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Outcome {
    /// Exit 0.
    Ok,
    /// Exit 1 with an `error:` line.
    CleanError,
    /// Failed without an `error:` line (another exit status, or a message of another form).
    OtherError,
    /// Past the time limit, but stopped by SIGINT: a long run that obeys Ctrl-C.
    Slow,
    Panic,
    Abort,
    Hang,
    FilesLeft,
}

impl Outcome {
    pub const ALL: [Outcome; 8] = [
        Outcome::Ok,
        Outcome::CleanError,
        Outcome::OtherError,
        Outcome::Slow,
        Outcome::Panic,
        Outcome::Abort,
        Outcome::Hang,
        Outcome::FilesLeft,
    ];

    pub fn name(self) -> &'static str {
        match self {
            Outcome::Ok => "ok",
            Outcome::CleanError => "clean_error",
            Outcome::OtherError => "other_error",
            Outcome::Slow => "slow",
            Outcome::Panic => "panic",
            Outcome::Abort => "abort",
            Outcome::Hang => "hang",
            Outcome::FilesLeft => "files_left",
        }
    }

    /// The outcomes the acceptance counts as bugs.
    pub fn is_failure(self) -> bool {
        matches!(
            self,
            Outcome::Panic | Outcome::Abort | Outcome::Hang | Outcome::FilesLeft
        )
    }

    /// Worth a reproducer folder: the bugs, and the failures of no recognised form.
    pub fn is_kept(self) -> bool {
        self.is_failure() || self == Outcome::OtherError
    }
}

#[derive(Clone, Debug)]
pub struct Verdict {
    pub outcome: Outcome,
    /// For a clean error: the error line names `file:line:col`.
    pub located: bool,
    /// One crash class, one signature: the panic location, the abort kind, the first error line.
    pub signature: String,
    /// The line of stderr the verdict rests on.
    pub detail: String,
}

/// How the fuzzer judges files a run left behind.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum FilesRule {
    /// Any change is a bug, even after success (`check`).
    Never,
    /// A failed run may leave only files it marked incomplete in `esys-rs.status`.
    OnlyMarked,
    /// Not judged (for example a command that writes a report even when it fails).
    Ignore,
}

/// Classify a finished run. `changes` is the folder's difference (see `snapshot::diff`), `status`
/// the content of the status file the run left, if any.
pub fn classify(
    r: &RunResult,
    changes: &[String],
    rule: FilesRule,
    status: Option<&str>,
) -> Verdict {
    let text = r.stderr_text();
    let v = crash(r, &text).unwrap_or_else(|| by_exit(r, &text));
    if matches!(v.outcome, Outcome::Panic | Outcome::Abort | Outcome::Hang) {
        return v;
    }
    match files_left(&v, changes, rule, status) {
        Some(f) => f,
        None => v,
    }
}

fn verdict(outcome: Outcome, signature: String, detail: &str) -> Verdict {
    Verdict {
        outcome,
        located: false,
        signature,
        detail: detail.chars().take(300).collect(),
    }
}

/// Panics, aborts and hangs, from the stderr text first: a panic inside a run that then timed out
/// is still the panic.
fn crash(r: &RunResult, text: &str) -> Option<Verdict> {
    if let Some(i) = text.find("panicked at ") {
        let rest = &text[i + "panicked at ".len()..];
        let loc = rest
            .split([':', '\n'])
            .take(3)
            .collect::<Vec<_>>()
            .join(":");
        let msg = rest.lines().nth(1).unwrap_or("").trim();
        let loc = loc.trim_end_matches(':').to_string();
        return Some(verdict(
            Outcome::Panic,
            format!("panic at {loc}"),
            &format!("{loc}: {msg}"),
        ));
    }
    if let Some(l) = text
        .lines()
        .find(|l| l.contains("has overflowed its stack"))
    {
        return Some(verdict(Outcome::Abort, "stack overflow".into(), l));
    }
    if let Some(l) = text
        .lines()
        .find(|l| l.contains("memory allocation of") && l.contains("failed"))
    {
        return Some(verdict(Outcome::Abort, "allocation failure".into(), l));
    }
    match r.ending {
        Ending::Exited(101) => Some(verdict(Outcome::Panic, "exit 101".into(), last_line(text))),
        Ending::Signalled(sig) => Some(verdict(Outcome::Abort, signal_name(sig), last_line(text))),
        Ending::TimedOut { stopped: false } => {
            Some(verdict(Outcome::Hang, "hang".into(), last_line(text)))
        }
        _ => None,
    }
}

fn by_exit(r: &RunResult, text: &str) -> Verdict {
    if let Ending::TimedOut { .. } = r.ending {
        return verdict(Outcome::Slow, "slow".into(), last_line(text));
    }
    if r.ending == Ending::Exited(0) {
        return verdict(Outcome::Ok, "ok".into(), "");
    }
    let err = text.lines().find(|l| is_error_line(l));
    match (err, &r.ending) {
        (Some(l), Ending::Exited(1)) => Verdict {
            located: is_located(l),
            ..verdict(Outcome::CleanError, normalise(l), l)
        },
        (l, e) => {
            let l = l.unwrap_or_else(|| text.lines().next().unwrap_or(""));
            verdict(Outcome::OtherError, format!("{e:?}: {}", normalise(l)), l)
        }
    }
}

fn files_left(
    v: &Verdict,
    changes: &[String],
    rule: FilesRule,
    status: Option<&str>,
) -> Option<Verdict> {
    let judged = match rule {
        FilesRule::Ignore => false,
        FilesRule::Never => true,
        FilesRule::OnlyMarked => v.outcome != Outcome::Ok,
    };
    if !judged || changes.is_empty() {
        return None;
    }
    let marked = status.is_some_and(|s| s.contains("incomplete") || s.contains("complete"));
    // A failed run may keep what it wrote if it says so; it may never touch the inputs.
    let bad: Vec<&String> = changes
        .iter()
        .filter(|c| rule == FilesRule::Never || !c.starts_with('+') || !marked)
        .collect();
    let first = bad.first()?;
    let kinds: String = {
        let mut k: Vec<char> = bad.iter().filter_map(|c| c.chars().next()).collect();
        k.sort();
        k.dedup();
        k.into_iter().collect()
    };
    Some(verdict(
        Outcome::FilesLeft,
        format!(
            "files_left {kinds} after {} ({})",
            v.outcome.name(),
            normalise(first)
        ),
        &format!("{} change(s), first {first}; {}", bad.len(), v.detail),
    ))
}

/// `file:line:col: error: ...`, `name: error: ...` or `error: ...`.
pub fn is_error_line(l: &str) -> bool {
    l.starts_with("error: ") || l.contains(": error: ")
}

pub fn is_located(l: &str) -> bool {
    let Some(head) = l.split(": error: ").next() else {
        return false;
    };
    let parts: Vec<&str> = head.rsplitn(3, ':').collect();
    parts.len() == 3
        && parts[..2]
            .iter()
            .all(|p| !p.is_empty() && p.bytes().all(|b| b.is_ascii_digit()))
}

fn last_line(text: &str) -> &str {
    text.lines()
        .rev()
        .find(|l| !l.trim().is_empty())
        .unwrap_or("")
}

/// Digit runs become `N` and quoted text `'…'`, so one error with other values is one class.
pub fn normalise(l: &str) -> String {
    let mut out = String::new();
    let mut quote: Option<char> = None;
    for c in l.chars() {
        match quote {
            Some(q) if c == q => {
                out.push('…');
                out.push(c);
                quote = None;
            }
            Some(_) => {}
            None if c == '\'' => {
                out.push(c);
                quote = Some(c);
            }
            None if c.is_ascii_digit() => {
                if !out.ends_with('N') {
                    out.push('N');
                }
            }
            None => out.push(c),
        }
        if out.len() > 160 {
            break;
        }
    }
    out
}

fn signal_name(sig: i32) -> String {
    let n = match sig {
        libc::SIGABRT => "SIGABRT",
        libc::SIGSEGV => "SIGSEGV",
        libc::SIGBUS => "SIGBUS",
        libc::SIGILL => "SIGILL",
        libc::SIGFPE => "SIGFPE",
        libc::SIGKILL => "SIGKILL",
        libc::SIGXFSZ => "SIGXFSZ (file size limit)",
        libc::SIGXCPU => "SIGXCPU",
        libc::SIGINT => "SIGINT",
        libc::SIGTERM => "SIGTERM",
        _ => return format!("signal {sig}"),
    };
    n.to_string()
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::time::Duration;

    fn result(ending: Ending, stderr: &str) -> RunResult {
        RunResult {
            ending,
            stdout: vec![],
            stderr: stderr.as_bytes().to_vec(),
            elapsed: Duration::ZERO,
        }
    }

    fn outcome(ending: Ending, stderr: &str) -> Verdict {
        classify(&result(ending, stderr), &[], FilesRule::Never, None)
    }

    #[test]
    fn located_clean_error() {
        let v = outcome(
            Ending::Exited(1),
            "deck.py:3:7: error: name 'x' is not defined\n",
        );
        assert_eq!(v.outcome, Outcome::CleanError);
        assert!(v.located);
        let v = outcome(Ending::Exited(1), "esys-rs: error: cannot open 'a.geo'\n");
        assert_eq!(v.outcome, Outcome::CleanError);
        assert!(!v.located);
    }

    #[test]
    fn panics_aborts_hangs() {
        let p = "thread 'main' panicked at src/a.rs:12:5:\nattempt to divide with overflow\n";
        let v = outcome(Ending::Exited(101), p);
        assert_eq!(
            (v.outcome, v.signature.as_str()),
            (Outcome::Panic, "panic at src/a.rs:12:5")
        );
        let so = "\nthread 'main' has overflowed its stack\nfatal runtime error: stack overflow\n";
        assert_eq!(
            outcome(Ending::Signalled(libc::SIGABRT), so).signature,
            "stack overflow"
        );
        let v = outcome(Ending::Signalled(libc::SIGSEGV), "");
        assert_eq!(
            (v.outcome, v.signature.as_str()),
            (Outcome::Abort, "SIGSEGV")
        );
        assert_eq!(
            outcome(Ending::TimedOut { stopped: false }, "").outcome,
            Outcome::Hang
        );
        assert_eq!(
            outcome(Ending::TimedOut { stopped: true }, "").outcome,
            Outcome::Slow
        );
    }

    #[test]
    fn files_left_rules() {
        let ok = result(Ending::Exited(0), "");
        let created = ["+ out.dat".to_string()];
        let v = classify(&ok, &created, FilesRule::Never, None);
        assert_eq!(v.outcome, Outcome::FilesLeft, "check must write nothing");
        let v = classify(&ok, &created, FilesRule::OnlyMarked, None);
        assert_eq!(v.outcome, Outcome::Ok, "a successful run keeps its outputs");
        let failed = result(Ending::Exited(1), "error: x\n");
        let v = classify(&failed, &created, FilesRule::OnlyMarked, None);
        assert_eq!(v.outcome, Outcome::FilesLeft);
        let marked = Some("esys-rs run status: incomplete: error");
        let v = classify(&failed, &created, FilesRule::OnlyMarked, marked);
        assert_eq!(
            v.outcome,
            Outcome::CleanError,
            "marked incomplete outputs may stay"
        );
        let changed = ["~ deck.py".to_string()];
        let v = classify(&failed, &changed, FilesRule::OnlyMarked, marked);
        assert_eq!(v.outcome, Outcome::FilesLeft, "inputs may never change");
    }
}
