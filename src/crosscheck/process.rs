//! Running one code's child process: its own process group, a wall-clock limit, and no orphans.
//!
//! The child (and everything it starts, such as mpirun's ranks) runs in a new process group, so
//! one `kill(-pgid)` ends all of it. The group is killed when the limit expires, when the
//! cross-checker is asked to stop (SIGINT/SIGTERM, [`crate::interrupt`]), and when the guard is
//! dropped on any early return or panic. `PR_SET_PDEATHSIG` ends the direct child should the
//! cross-checker itself be killed outright.

use std::os::unix::process::CommandExt;
use std::path::Path;
use std::process::{Child, Command, ExitStatus, Stdio};
use std::time::{Duration, Instant};

/// How often the child is polled.
const POLL: Duration = Duration::from_millis(20);
/// How long a group asked to stop (SIGTERM) gets before SIGKILL.
const GRACE: Duration = Duration::from_secs(2);

/// A running child that is the leader of its own process group; dropping it ends the group.
struct Group {
    child: Child,
    reaped: bool,
}

impl Group {
    fn pgid(&self) -> libc::pid_t {
        self.child.id() as libc::pid_t
    }

    /// SIGTERM to the whole group, SIGKILL after the grace time, then reap the leader.
    fn kill(&mut self) {
        if self.reaped {
            return;
        }
        // SAFETY: plain syscalls on the group this process created; the leader is not reaped
        // yet, so the group id cannot have been reused.
        unsafe { libc::kill(-self.pgid(), libc::SIGTERM) };
        let t0 = Instant::now();
        while t0.elapsed() < GRACE {
            if let Ok(Some(_)) = self.child.try_wait() {
                break;
            }
            std::thread::sleep(POLL);
        }
        // stragglers of the group (mpirun's ranks) and a leader that ignored SIGTERM
        unsafe { libc::kill(-self.pgid(), libc::SIGKILL) };
        let _ = self.child.wait();
        self.reaped = true;
    }
}

impl Drop for Group {
    fn drop(&mut self) {
        self.kill();
    }
}

/// Start `cmd` in `dir` with its output in `dir/run.log`, wait for it at most `limit_s` seconds;
/// returns the wall time. `what` (the code's name) starts every message.
pub fn run_logged(mut cmd: Command, dir: &Path, what: &str, limit_s: f64) -> Result<f64, String> {
    let log_path = dir.join("run.log");
    let log = std::fs::File::create(&log_path)
        .map_err(|e| format!("{what}: cannot create '{}': {e}", log_path.display()))?;
    let log2 = log.try_clone().map_err(|e| format!("{what}: {e}"))?;
    cmd.current_dir(dir)
        .stdin(Stdio::null())
        .stdout(log2)
        .stderr(log);
    own_group(&mut cmd);
    let t0 = Instant::now();
    let child = cmd
        .spawn()
        .map_err(|e| format!("{what}: cannot start: {e}"))?;
    let mut g = Group {
        child,
        reaped: false,
    };
    let status = wait(&mut g, what, limit_s, t0)?;
    let wall = t0.elapsed().as_secs_f64();
    if !status.success() {
        return Err(format!(
            "{what} failed ({status}); last lines of {}:\n  {}",
            log_path.display(),
            tail(&log_path, 8).join("\n  ")
        ));
    }
    Ok(wall)
}

/// Make `cmd`'s child the leader of a new process group (so one `kill(-pgid)` ends it and all it
/// starts, and a terminal's Ctrl-C reaches only this process, which then stops it once), and have
/// the kernel kill it should this process die outright (`PR_SET_PDEATHSIG`).
pub fn own_group(cmd: &mut Command) {
    cmd.process_group(0);
    // SAFETY: getpid before the fork; in the child only async-signal-safe syscalls.
    let parent = unsafe { libc::getpid() };
    unsafe {
        cmd.pre_exec(move || {
            if libc::prctl(
                libc::PR_SET_PDEATHSIG,
                libc::SIGKILL as libc::c_ulong,
                0,
                0,
                0,
            ) != 0
            {
                return Err(std::io::Error::last_os_error());
            }
            // this process died between fork and prctl: nobody would reap or kill the child
            if libc::getppid() != parent {
                return Err(std::io::Error::from_raw_os_error(libc::ESRCH));
            }
            Ok(())
        });
    }
}

/// Poll the child until it exits, the limit passes or a stop is requested.
fn wait(g: &mut Group, what: &str, limit_s: f64, t0: Instant) -> Result<ExitStatus, String> {
    // validated by the caller; a non-finite value would make from_secs_f64 panic
    let limit = Duration::from_secs_f64(if limit_s.is_finite() {
        limit_s.clamp(0.0, 1e9)
    } else {
        1e9
    });
    loop {
        match g.child.try_wait() {
            Ok(Some(s)) => {
                g.reaped = true;
                return Ok(s);
            }
            Ok(None) => {}
            Err(e) => return Err(format!("{what}: cannot wait for its process: {e}")),
        }
        if let Some(sig) = crate::interrupt::requested() {
            g.kill();
            return Err(format!(
                "{what}: stopped by {sig}; its processes were killed"
            ));
        }
        if t0.elapsed() >= limit {
            g.kill();
            return Err(format!(
                "{what}: still running after its time limit of {limit_s} s; its processes were killed (set `time_limit = SECONDS` in the case or pass --time-limit)"
            ));
        }
        std::thread::sleep(POLL);
    }
}

/// The last `n` lines of a log (lossy UTF-8; empty when unreadable).
fn tail(path: &Path, n: usize) -> Vec<String> {
    let bytes = std::fs::read(path).unwrap_or_default();
    let text = String::from_utf8_lossy(&bytes);
    let mut lines: Vec<String> = text.lines().rev().take(n).map(String::from).collect();
    lines.reverse();
    lines
}
