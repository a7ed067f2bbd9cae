//! The run status file: a run says it has finished only when it has.
//!
//! `esys-rs run` writes `esys-rs.status` in the output folder when the first time step is about
//! to be taken (`running`), and rewrites it at the end: `complete`, or `incomplete: <why>` for a
//! run stopped by a signal or an error after some outputs were written. A run killed outright
//! (SIGKILL, power loss) leaves `running`, which readers treat as incomplete too. Readers of run
//! folders (`esys-rs analyze`, `compare --reuse`) call [`require_complete`]: a folder without the
//! file (real ESyS-Particle's outputs, or an older run) is accepted as it is.

use std::path::{Path, PathBuf};

/// The file name, in the run's output folder.
pub const STATUS_FILE: &str = "esys-rs.status";

/// The first line's prefix; the state follows it.
const HEADER: &str = "esys-rs run status: ";

/// What a status file says.
#[derive(Debug, Clone, PartialEq)]
pub enum State {
    Running,
    Complete,
    Incomplete(String),
}

/// A status file this process owns.
#[derive(Debug)]
pub struct RunStatus {
    path: PathBuf,
    detail: String,
}

impl RunStatus {
    /// Write `running` into `dir/esys-rs.status`. `detail` (for example the deck and its
    /// arguments) is kept on the following lines for a reader's benefit.
    pub fn begin(dir: &Path, detail: &str) -> Result<RunStatus, String> {
        let s = RunStatus {
            path: dir.join(STATUS_FILE),
            detail: detail.to_string(),
        };
        s.write("running")?;
        Ok(s)
    }

    pub fn path(&self) -> &Path {
        &self.path
    }

    /// The run finished: every output is whole.
    pub fn complete(&self) -> Result<(), String> {
        self.write("complete")
    }

    /// The run stopped early; its outputs end at the last complete step.
    pub fn incomplete(&self, why: &str) -> Result<(), String> {
        let one_line = why.replace(['\n', '\r'], " ");
        self.write(&format!("incomplete: {one_line}"))
    }

    /// Written whole (through a part file renamed into place), so a reader never sees half a
    /// status.
    fn write(&self, state: &str) -> Result<(), String> {
        let text = format!("{HEADER}{state}\n{}\n", self.detail);
        super::write_whole(&self.path, text.as_bytes(), &mut Vec::new()).map_err(|e| {
            let m = e.to_string();
            m.strip_prefix("error: ").unwrap_or(&m).to_string()
        })
    }
}

/// The state recorded in `dir`, or `None` when the folder has no status file.
pub fn read(dir: &Path) -> Result<Option<State>, String> {
    let path = dir.join(STATUS_FILE);
    let text = match std::fs::read_to_string(&path) {
        Ok(t) => t,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(None),
        Err(e) => return Err(format!("cannot read '{}': {e}", path.display())),
    };
    let first = text.lines().next().unwrap_or("");
    let state = first.strip_prefix(HEADER).unwrap_or(first).trim();
    Ok(Some(match state {
        "complete" => State::Complete,
        "running" => State::Running,
        s => State::Incomplete(s.strip_prefix("incomplete: ").unwrap_or(s).to_string()),
    }))
}

/// `Ok` for a complete run or a folder without a status file; otherwise a message that says why
/// the folder's outputs must not be used as a whole run.
pub fn require_complete(dir: &Path) -> Result<(), String> {
    match read(dir)? {
        None | Some(State::Complete) => Ok(()),
        Some(State::Running) => Err(format!(
            "{}: the run in this folder did not finish ({STATUS_FILE} says 'running': it is still running, or it was killed); its outputs are incomplete",
            dir.display()
        )),
        Some(State::Incomplete(why)) => Err(format!(
            "{}: the run in this folder is incomplete ({why}); its outputs end early",
            dir.display()
        )),
    }
}
