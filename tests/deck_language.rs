//! The deck language: a pure-Python deck must print exactly what CPython prints, a legacy
//! Python 2 deck (print statements, tabs) must print what Python 2 would, and `esys-rs check`
//! validates without running time steps or leaving outputs.

mod common;

use std::process::Command;

/// What CPython prints running `deck` in `dir`.
fn cpython(dir: &std::path::Path, deck: &str) -> std::process::Output {
    let py = Command::new("python3")
        .arg(deck)
        .current_dir(dir)
        .output()
        .expect("python3 is on PATH (CI installs it)");
    assert!(
        py.status.success(),
        "CPython failed: {}",
        String::from_utf8_lossy(&py.stderr)
    );
    py
}

#[test]
fn python3_subset_prints_what_cpython_prints() {
    let dir = common::root().join("tests/decks");
    let py = cpython(&dir, "lang_py3.py");
    // (in a copy: a run writes its status file into its folder)
    let staged = common::stage(&dir);
    let out = common::run(staged.path(), "lang_py3.py", &[], 1);
    common::check_ok(&out, "esys-rs on lang_py3.py");
    assert_eq!(
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&py.stdout)
    );
}

/// `deck` (in tests/decks) run by `python` and by esys-rs, each in its own copy of the folder:
/// the same standard output. Returns what `python` printed.
fn prints_as(python: &str, deck: &str) -> std::process::Output {
    let dir = common::root().join("tests/decks");
    let (theirs, ours) = (common::stage(&dir), common::stage(&dir));
    let py = Command::new(python)
        .arg(deck)
        .current_dir(theirs.path())
        .output()
        .unwrap_or_else(|e| panic!("{python} (CI installs it): {e}"));
    assert!(
        py.status.success(),
        "{python} failed: {}",
        String::from_utf8_lossy(&py.stderr)
    );
    let out = common::run(ours.path(), deck, &[], 1);
    common::check_ok(&out, &format!("esys-rs on {deck}"));
    assert_eq!(
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&py.stdout)
    );
    py
}

#[test]
fn standard_library_prints_what_cpython_prints() {
    let dir = common::root().join("tests/decks");
    let py = prints_as("python3", "stdlib_py3.py");
    // check sees the folders it makes and the files it copies, moves and removes, in memory:
    // the same output, and nothing written
    let dry = common::stage(&dir);
    let before = common::files_deep(dry.path());
    let out = common::esys_rs(dry.path(), &["check", "stdlib_py3.py"]);
    common::check_ok(&out, "esys-rs check stdlib_py3.py");
    assert_eq!(
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&py.stdout)
    );
    assert_eq!(
        common::files_deep(dry.path()),
        before,
        "check wrote something"
    );
    assert!(!dry.path().join("out").exists(), "check made a folder");
}

#[test]
fn legacy_python2_deck_runs() {
    let dir = common::root().join("tests/decks");
    let staged = common::stage(&dir);
    let out = common::run(staged.path(), "lang_py2.py", &[], 1);
    common::check_ok(&out, "esys-rs on lang_py2.py");
    let expected = std::fs::read_to_string(dir.join("lang_py2.expected")).unwrap();
    assert_eq!(String::from_utf8_lossy(&out.stdout), expected);
}

#[test]
fn check_validates_without_running() {
    let root = common::root();
    let dir = common::stage(&root.join("esys_scripts/reference"));
    let out = Command::new(env!("CARGO_BIN_EXE_esys-rs"))
        .current_dir(dir.path())
        .args(["check", "gravity_deposit.py", "1"])
        .output()
        .unwrap();
    common::check_ok(&out, "check on gravity_deposit.py");
    for f in ["ekin.dat", "pos.0.dat", "snap_t=0_0.txt"] {
        assert!(!dir.path().join(f).exists(), "check wrote {f}");
    }
    let bad = common::stage(&root.join("tests/bad_inputs/09_wrong_keyword"));
    let out = Command::new(env!("CARGO_BIN_EXE_esys-rs"))
        .current_dir(bad.path())
        .args(["check", "deck.py"])
        .output()
        .unwrap();
    assert!(!out.status.success());
    let expected = std::fs::read_to_string(bad.path().join("expected.txt")).unwrap();
    assert_eq!(String::from_utf8_lossy(&out.stderr), expected);
}

#[test]
fn check_warns_where_real_esys_would_misbehave() {
    let dir = common::stage(&common::root().join("esys_scripts/reference"));
    // periodic x with one worker: real ESyS drops crossing particles
    let out = Command::new(env!("CARGO_BIN_EXE_esys-rs"))
        .current_dir(dir.path())
        .args(["check", "periodic_x.py", "1"])
        .output()
        .unwrap();
    common::check_ok(&out, "check periodic_x.py 1");
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("periodic x with 1 worker(s) along x: real ESyS needs at least 2"),
        "{err}"
    );
    // the same deck with two workers along x draws no such warning
    let out = Command::new(env!("CARGO_BIN_EXE_esys-rs"))
        .current_dir(dir.path())
        .args(["check", "periodic_x.py", "2"])
        .output()
        .unwrap();
    assert!(!String::from_utf8_lossy(&out.stderr).contains("periodic x with"));
}

/// A deck in its own folder, with the given extra files.
fn deck_dir(deck: &str, files: &[(&str, &str)]) -> tempfile::TempDir {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("deck.py"), deck).unwrap();
    for (name, text) in files {
        std::fs::write(dir.path().join(name), text).unwrap();
    }
    dir
}

const SIM: &str =
    "from esys.lsm import *\nsim = LsmMpi(numWorkerProcesses=1, mpiDimList=[1, 1, 1])\n";

#[test]
fn a_failed_run_keeps_a_file_it_appended_to_and_removes_one_it_created() {
    let deck = format!(
        "{SIM}a = open('notes.txt', 'a')\na.write('appended\\n')\nw = open('made.txt', 'w')\nw.write('new\\n')\nprint(undefined_name)\n"
    );
    let dir = deck_dir(&deck, &[("notes.txt", "kept\n")]);
    let out = common::run(dir.path(), "deck.py", &[], 1);
    assert!(!out.status.success());
    // appending does not make the file the run's own: it stays, with what was written
    let notes = std::fs::read_to_string(dir.path().join("notes.txt")).unwrap();
    assert_eq!(notes, "kept\nappended\n");
    assert!(
        !dir.path().join("made.txt").exists(),
        "the failed run left made.txt"
    );
}

#[test]
fn check_neither_creates_nor_truncates_files_opened_for_writing() {
    let deck = format!(
        "{SIM}w = open('old.txt', 'w')\nw.write('new\\n')\nw.close()\na = open('fresh.txt', 'a')\na.write('x')\na.close()\nprint(open('old.txt').read() + open('fresh.txt').read())\n"
    );
    let dir = deck_dir(&deck, &[("old.txt", "old\n")]);
    let out = common::esys_rs(dir.path(), &["check", "deck.py"]);
    common::check_ok(&out, "check of a deck that writes files");
    // the deck reads back what it wrote, as under run, from memory
    assert_eq!(String::from_utf8_lossy(&out.stdout), "new\nx\n");
    assert_eq!(
        std::fs::read_to_string(dir.path().join("old.txt")).unwrap(),
        "old\n"
    );
    assert!(
        !dir.path().join("fresh.txt").exists(),
        "check created fresh.txt"
    );
    // what a real open would refuse, check refuses too
    let dir = deck_dir("open('no/such/folder/x.txt', 'w')\n", &[]);
    let out = common::esys_rs(dir.path(), &["check", "deck.py"]);
    assert!(!out.status.success());
    assert_eq!(
        String::from_utf8_lossy(&out.stderr),
        "deck.py:1:1: error: cannot open 'no/such/folder/x.txt': no such file or directory\n  |\n1 | open('no/such/folder/x.txt', 'w')\n  | ^^^^^^^^^^^^^^^^^^^^^^^^^^^^^^^^^\n"
    );
}

#[test]
#[cfg(target_os = "linux")]
fn write_errors_are_reported_with_the_path_and_the_reason() {
    // /dev/full accepts the open and fails every write: a full disk
    for deck in [
        "f = open('/dev/full', 'w')\nf.write('x')\nf.close()\n",
        "f = open('/dev/full', 'w')\nf.write('x')\n",
    ] {
        let dir = deck_dir(deck, &[]);
        let out = common::run(dir.path(), "deck.py", &[], 1);
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(!out.status.success(), "{deck}: exit 0 on a full disk");
        assert!(
            err.contains("'/dev/full'") && err.contains("No space left on device"),
            "{deck}: {err}"
        );
    }
}

#[test]
#[cfg(unix)]
fn an_endless_loop_stops_on_sigint() {
    use std::time::{Duration, Instant};
    let dir = deck_dir("n = 0\nwhile True:\n    n += 1\n", &[]);
    let mut child = Command::new(env!("CARGO_BIN_EXE_esys-rs"))
        .current_dir(dir.path())
        .args(["run", "--quiet", "deck.py"])
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    std::thread::sleep(Duration::from_millis(500));
    // SAFETY: kill(2) on our own child's pid.
    unsafe {
        libc::kill(child.id() as i32, libc::SIGINT);
    }
    let t0 = Instant::now();
    let out = loop {
        if child.try_wait().unwrap().is_some() {
            break child.wait_with_output().unwrap();
        }
        assert!(
            t0.elapsed() < Duration::from_secs(10),
            "the deck did not stop within 10 s of SIGINT"
        );
        std::thread::sleep(Duration::from_millis(20));
    };
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("interrupted by SIGINT (Ctrl-C)"), "{err}");
}

/// A deck that grows without bound (each append small, so no single-operation limit fires) stops
/// with a located MemoryError once the process reaches half its address-space limit, instead of
/// an allocation abort or the machine's out-of-memory killer.
#[test]
fn a_deck_that_grows_forever_gets_a_memory_error() {
    use std::os::unix::process::CommandExt;
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(
        dir.path().join("grow.py"),
        "x = []\nwhile True:\n    x.append('y' * 1000)\n",
    )
    .unwrap();
    let mut cmd = Command::new(env!("CARGO_BIN_EXE_esys-rs"));
    cmd.current_dir(dir.path())
        .args(["run", "--quiet", "--threads=1", "grow.py"]);
    // SAFETY: setrlimit in the child before exec, nothing else.
    unsafe {
        cmd.pre_exec(|| {
            let lim = libc::rlimit {
                rlim_cur: 3 << 30,
                rlim_max: 3 << 30,
            };
            if libc::setrlimit(libc::RLIMIT_AS, &lim) != 0 {
                return Err(std::io::Error::last_os_error());
            }
            Ok(())
        });
    }
    let out = cmd.output().unwrap();
    assert_eq!(out.status.code(), Some(1));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.starts_with("grow.py:3:5: error: MemoryError: the deck has grown esys-rs to ")
            && err.contains("more than the 1536 MiB it may use"),
        "{err}"
    );
}

/// `esys.lsm.util.InstallInfo` against Debian's ESyS (its `esys.lsm` lives under Debian's
/// `/usr/bin/python3`, no MPI needed for this module): the same package name, version and
/// data-file lookup. (Its directories and `havePovray`/`haveVtk` describe each install and
/// differ on purpose: README.)
#[test]
fn install_info_answers_as_esys_s_does() {
    prints_as("/usr/bin/python3", "install_info.py");
}
