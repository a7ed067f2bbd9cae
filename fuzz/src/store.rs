//! Reproducer folders: `DIR/<outcome>/<n>/` per crash class (first one found), with the input
//! and the files staged beside it (`input/`), the command line, stderr, stdout and the verdict.

use crate::classify::Verdict;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// Most folders per outcome: an outcome whose signature varies with the input (other errors)
/// must not write thousands.
const MAX_PER_OUTCOME: usize = 200;

/// One mutant worth keeping.
pub struct Finding<'a> {
    pub verdict: &'a Verdict,
    /// The run folder's files as they were staged (the mutant among them).
    pub files: &'a [(String, Vec<u8>)],
    pub exe: &'a Path,
    pub args: &'a [String],
    pub stderr: &'a [u8],
    pub stdout: &'a [u8],
    /// Seed, iteration, the seed file it came from, the mutators applied, the file changes.
    pub notes: String,
}

/// A class found: its folder and how many mutants fell in it.
#[derive(Clone, Debug)]
pub struct Class {
    pub outcome: &'static str,
    pub folder: Option<PathBuf>,
    pub detail: String,
    pub hits: usize,
}

#[derive(Default)]
pub struct Store {
    out: Option<PathBuf>,
    pub classes: BTreeMap<String, Class>,
    per_outcome: BTreeMap<&'static str, usize>,
}

impl Store {
    pub fn new(out: Option<PathBuf>) -> Store {
        Store {
            out,
            ..Store::default()
        }
    }

    /// Count `f` in its class; write its folder if the class is new. The folder, if written.
    pub fn keep(&mut self, f: &Finding) -> std::io::Result<Option<PathBuf>> {
        let v = f.verdict;
        let key = format!("{}: {}", v.outcome.name(), v.signature);
        if let Some(c) = self.classes.get_mut(&key) {
            c.hits += 1;
            return Ok(None);
        }
        let n = self.per_outcome.entry(v.outcome.name()).or_insert(0);
        let folder = match &self.out {
            Some(out) if *n < MAX_PER_OUTCOME => {
                let dir = out.join(v.outcome.name()).join(n.to_string());
                write_folder(&dir, f)?;
                Some(dir)
            }
            _ => None,
        };
        *n += 1;
        let class = Class {
            outcome: v.outcome.name(),
            folder: folder.clone(),
            detail: v.detail.clone(),
            hits: 1,
        };
        self.classes.insert(key, class);
        Ok(folder)
    }
}

/// Write the reproducer folder `dir` for `f` (replacing an older one from another campaign).
pub fn write_folder(dir: &Path, f: &Finding) -> std::io::Result<()> {
    let _ = std::fs::remove_dir_all(dir);
    let input = dir.join("input");
    std::fs::create_dir_all(&input)?;
    for (name, bytes) in f.files {
        std::fs::write(input.join(name), bytes)?;
    }
    let cmd = shell_line(f.exe, f.args);
    std::fs::write(dir.join("cmd.txt"), format!("{cmd}\n"))?;
    // The script stages a copy, so running it twice gives the same result.
    let script = format!(
        "#!/bin/sh\n# Reproduce in a fresh copy of input/.\nd=$(mktemp -d)\ncp -r \"$(dirname \"$0\")/input/.\" \"$d\"\ncd \"$d\" && {cmd}\necho \"exit $? in $d\"\n"
    );
    std::fs::write(dir.join("repro.sh"), script)?;
    std::fs::write(dir.join("stderr.txt"), f.stderr)?;
    std::fs::write(dir.join("stdout.txt"), f.stdout)?;
    let v = f.verdict;
    let text = format!(
        "outcome: {}\nsignature: {}\ndetail: {}\n{}\n",
        v.outcome.name(),
        v.signature,
        v.detail,
        f.notes
    );
    std::fs::write(dir.join("outcome.txt"), text)
}

/// `exe args` quoted for sh.
pub fn shell_line(exe: &Path, args: &[String]) -> String {
    let q = |s: &str| {
        if s.bytes()
            .all(|b| b.is_ascii_alphanumeric() || b"-_./=".contains(&b))
        {
            s.to_string()
        } else {
            format!("'{}'", s.replace('\'', "'\\''"))
        }
    };
    std::iter::once(q(&exe.to_string_lossy()))
        .chain(args.iter().map(|a| q(a)))
        .collect::<Vec<_>>()
        .join(" ")
}
