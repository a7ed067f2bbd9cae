//! Helpers shared by the integration tests: run the `esys-rs` binary on a deck in a fresh folder.

#![allow(dead_code)]

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

pub fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// Copy the decks, helper modules and .geo files of `src_dir` into a new temporary folder.
pub fn stage(src_dir: &Path) -> tempfile::TempDir {
    let dir = tempfile::tempdir().expect("temp dir");
    for e in std::fs::read_dir(src_dir).expect("deck folder") {
        let p = e.unwrap().path();
        if p.is_file() {
            std::fs::copy(&p, dir.path().join(p.file_name().unwrap())).unwrap();
        }
    }
    dir
}

/// `esys-rs run DECK ARGS` in `dir`, with `threads` worker threads.
pub fn run(dir: &Path, deck: &str, args: &[&str], threads: usize) -> Output {
    Command::new(env!("CARGO_BIN_EXE_esys-rs"))
        .current_dir(dir)
        .arg("run")
        .arg("--quiet")
        .arg(format!("--threads={threads}"))
        .arg(deck)
        .args(args)
        .output()
        .expect("esys-rs runs")
}

pub fn check_ok(o: &Output, what: &str) {
    assert!(
        o.status.success(),
        "{what} failed ({}):\nstdout:\n{}\nstderr:\n{}",
        o.status,
        String::from_utf8_lossy(&o.stdout),
        String::from_utf8_lossy(&o.stderr)
    );
}
