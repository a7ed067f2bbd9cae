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

/// Copy a folder and everything under it into a new temporary folder.
pub fn stage_tree(src_dir: &Path) -> tempfile::TempDir {
    fn copy(from: &Path, to: &Path) {
        for e in std::fs::read_dir(from).expect("folder") {
            let p = e.unwrap().path();
            let dest = to.join(p.file_name().unwrap());
            if p.is_dir() {
                std::fs::create_dir(&dest).unwrap();
                copy(&p, &dest);
            } else {
                std::fs::copy(&p, &dest).unwrap();
            }
        }
    }
    let dir = tempfile::tempdir().expect("temp dir");
    copy(src_dir, dir.path());
    dir
}

/// `esys-rs ARGS` in `dir`.
pub fn esys_rs(dir: &Path, args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_esys-rs"))
        .current_dir(dir)
        .args(args)
        .output()
        .expect("esys-rs runs")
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

/// Every file under `dir` (relative path) with its bytes, so a changed file shows too.
pub fn files_deep(dir: &Path) -> std::collections::BTreeMap<String, Vec<u8>> {
    let mut out = std::collections::BTreeMap::new();
    let mut todo = vec![dir.to_path_buf()];
    while let Some(d) = todo.pop() {
        for e in std::fs::read_dir(&d).unwrap() {
            let p = e.unwrap().path();
            if p.is_dir() {
                todo.push(p);
            } else {
                let rel = p.strip_prefix(dir).unwrap().display().to_string();
                out.insert(rel, std::fs::read(&p).unwrap());
            }
        }
    }
    out
}
