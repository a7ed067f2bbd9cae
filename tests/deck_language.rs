//! The deck language: a pure-Python deck must print exactly what CPython prints, a legacy
//! Python 2 deck (print statements, tabs) must print what Python 2 would, and `esys-rs check`
//! validates without running time steps or leaving outputs.

mod common;

use std::process::Command;

#[test]
fn python3_subset_prints_what_cpython_prints() {
    let dir = common::root().join("tests/decks");
    let py = Command::new("python3")
        .arg("lang_py3.py")
        .current_dir(&dir)
        .output()
        .expect("python3 is on PATH (CI installs it)");
    assert!(
        py.status.success(),
        "CPython failed: {}",
        String::from_utf8_lossy(&py.stderr)
    );
    let out = common::run(&dir, "lang_py3.py", &[], 1);
    common::check_ok(&out, "esys-rs on lang_py3.py");
    assert_eq!(
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&py.stdout)
    );
}

#[test]
fn legacy_python2_deck_runs() {
    let dir = common::root().join("tests/decks");
    let out = common::run(&dir, "lang_py2.py", &[], 1);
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
