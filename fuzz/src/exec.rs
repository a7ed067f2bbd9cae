//! Running `esys-rs` once: a child in its own process group, with an address-space, file-size and
//! core-dump limit, its output captured, and a wall-clock limit. On expiry the group is sent
//! SIGINT first (a run must stop promptly on Ctrl-C) and SIGKILL after a grace period; the whole
//! group, because `compare` starts esys-rs children of its own.

use std::io::Read;
use std::os::unix::process::{CommandExt, ExitStatusExt};
use std::path::Path;
use std::process::{Child, Command, Stdio};
use std::thread::JoinHandle;
use std::time::{Duration, Instant};

/// Most output kept per stream: a mutant printing a huge list must not fill the fuzzer's memory.
const KEEP_BYTES: usize = 1 << 20;

#[derive(Clone, Debug)]
pub struct Limits {
    pub timeout: Duration,
    /// How long a child may take to stop after SIGINT before it is killed.
    pub grace: Duration,
    pub mem_bytes: u64,
    pub file_bytes: u64,
}

impl Default for Limits {
    fn default() -> Limits {
        Limits {
            timeout: Duration::from_secs(5),
            grace: Duration::from_secs(3),
            mem_bytes: 4 << 30,
            file_bytes: 256 << 20,
        }
    }
}

#[derive(Clone, Debug, PartialEq)]
pub enum Ending {
    Exited(i32),
    Signalled(i32),
    /// Past the time limit; `stopped` says whether SIGINT ended it within the grace period.
    TimedOut {
        stopped: bool,
    },
}

#[derive(Clone, Debug)]
pub struct RunResult {
    pub ending: Ending,
    pub stdout: Vec<u8>,
    pub stderr: Vec<u8>,
    pub elapsed: Duration,
}

impl RunResult {
    pub fn stderr_text(&self) -> String {
        String::from_utf8_lossy(&self.stderr).into_owned()
    }
}

/// Run `exe args` in `dir` under `limits`, with `env` added to the environment.
pub fn run(
    exe: &Path,
    args: &[String],
    dir: &Path,
    limits: &Limits,
    env: &[(&str, &str)],
) -> std::io::Result<RunResult> {
    let start = Instant::now();
    let mut cmd = Command::new(exe);
    cmd.args(args)
        .current_dir(dir)
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped());
    for (k, v) in env {
        cmd.env(k, v);
    }
    let (mem, fsize) = (limits.mem_bytes, limits.file_bytes);
    // SAFETY: the closure only calls async-signal-safe libc functions between fork and exec.
    unsafe {
        cmd.pre_exec(move || confine(mem, fsize));
    }
    let mut child = cmd.spawn()?;
    let out = drain(child.stdout.take());
    let err = drain(child.stderr.take());
    let ending = wait(&mut child, limits)?;
    Ok(RunResult {
        ending,
        stdout: out.join().unwrap_or_default(),
        stderr: err.join().unwrap_or_default(),
        elapsed: start.elapsed(),
    })
}

/// In the child: a process group of its own (so the fuzzer can signal its descendants too) and
/// the resource limits.
fn confine(mem: u64, fsize: u64) -> std::io::Result<()> {
    let set = |res, v: u64| {
        let lim = libc::rlimit {
            rlim_cur: v as libc::rlim_t,
            rlim_max: v as libc::rlim_t,
        };
        // SAFETY: setrlimit reads the struct only.
        if unsafe { libc::setrlimit(res, &lim) } != 0 {
            return Err(std::io::Error::last_os_error());
        }
        Ok(())
    };
    // SAFETY: setpgid on the calling process.
    if unsafe { libc::setpgid(0, 0) } != 0 {
        return Err(std::io::Error::last_os_error());
    }
    set(libc::RLIMIT_AS, mem)?;
    set(libc::RLIMIT_FSIZE, fsize)?;
    // Aborts are expected here; a core file for each would be slow and fill the disk.
    set(libc::RLIMIT_CORE, 0)
}

/// Read a pipe to its end on a thread of its own, keeping the first [`KEEP_BYTES`].
fn drain<R: Read + Send + 'static>(pipe: Option<R>) -> JoinHandle<Vec<u8>> {
    std::thread::spawn(move || {
        let mut kept = Vec::new();
        let Some(mut p) = pipe else { return kept };
        let mut buf = [0u8; 8192];
        while let Ok(n) = p.read(&mut buf) {
            if n == 0 {
                break;
            }
            let room = KEEP_BYTES.saturating_sub(kept.len());
            kept.extend_from_slice(&buf[..n.min(room)]);
        }
        kept
    })
}

fn wait(child: &mut Child, limits: &Limits) -> std::io::Result<Ending> {
    let pgid = child.id() as libc::pid_t;
    if let Some(s) = poll_until(child, limits.timeout)? {
        kill_group(pgid, libc::SIGKILL); // descendants left behind by a parent that exited
        return Ok(ending_of(s));
    }
    kill_group(pgid, libc::SIGINT);
    let stopped = poll_until(child, limits.grace)?.is_some();
    kill_group(pgid, libc::SIGKILL);
    if !stopped {
        child.wait()?;
    }
    Ok(Ending::TimedOut { stopped })
}

/// Poll the child until it exits or `limit` passes; the delay grows so that quick runs cost
/// little and long ones few wake-ups.
fn poll_until(
    child: &mut Child,
    limit: Duration,
) -> std::io::Result<Option<std::process::ExitStatus>> {
    let start = Instant::now();
    let mut nap = Duration::from_micros(200);
    loop {
        if let Some(s) = child.try_wait()? {
            return Ok(Some(s));
        }
        if start.elapsed() >= limit {
            return Ok(None);
        }
        std::thread::sleep(nap);
        nap = (nap * 2).min(Duration::from_millis(20));
    }
}

fn kill_group(pgid: libc::pid_t, sig: libc::c_int) {
    // SAFETY: signals the child's own group only (it called setpgid(0, 0)).
    unsafe {
        libc::kill(-pgid, sig);
    }
}

fn ending_of(s: std::process::ExitStatus) -> Ending {
    match (s.code(), s.signal()) {
        (Some(c), _) => Ending::Exited(c),
        (None, Some(sig)) => Ending::Signalled(sig),
        (None, None) => Ending::Exited(-1),
    }
}
