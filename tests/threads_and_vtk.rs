//! Determinism and the VTK route: the same deck with 1 and with 2 threads writes byte-identical
//! files (forces are gathered per particle in a fixed order, never with atomics), and Debian's
//! `dump2vtk` converts an esys-rs snapshot series into ParaView-readable .vtu files.

mod common;

use std::collections::BTreeMap;
use std::path::Path;
use std::process::Command;

fn outputs(dir: &Path, inputs: &[String]) -> BTreeMap<String, Vec<u8>> {
    std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| !inputs.contains(&p.file_name().unwrap().to_string_lossy().into_owned()))
        .map(|p| {
            (
                p.file_name().unwrap().to_string_lossy().into_owned(),
                std::fs::read(&p).unwrap(),
            )
        })
        .collect()
}

#[test]
fn one_and_two_threads_write_identical_bytes() {
    // 5058 particles: above the sizes from which contacts, gathering and integration run in parallel
    let src = common::root().join("esys_scripts/column_collapse");
    let inputs: Vec<String> = std::fs::read_dir(&src)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    let mut runs = Vec::new();
    for threads in [1, 2] {
        let dir = common::stage(&src);
        let out = common::run(dir.path(), "column.py", &["small", "1500"], threads);
        common::check_ok(&out, &format!("column.py with {threads} thread(s)"));
        runs.push(outputs(dir.path(), &inputs));
    }
    assert!(
        runs[0].len() >= 8,
        "expected the deck's output files, found {:?}",
        runs[0].keys()
    );
    assert_eq!(
        runs[0].keys().collect::<Vec<_>>(),
        runs[1].keys().collect::<Vec<_>>()
    );
    for (name, bytes) in &runs[0] {
        assert!(
            bytes == &runs[1][name],
            "{name} differs between 1 and 2 threads"
        );
    }
}

#[test]
fn dump2vtk_converts_an_esys_rs_snapshot_series() {
    let Ok(which) = Command::new("sh")
        .args(["-c", "command -v dump2vtk"])
        .output()
    else {
        return;
    };
    if !which.status.success() {
        panic!(
            "dump2vtk is not installed: apt-get install esys-particle (the CI script installs it)"
        );
    }
    let dir = common::stage(&common::root().join("esys_scripts/reference"));
    common::check_ok(
        &common::run(dir.path(), "gravity_deposit.py", &["1"], 2),
        "gravity_deposit.py",
    );
    let conv = Command::new("dump2vtk")
        .current_dir(dir.path())
        .args(["-i", "snap", "-o", "vtk_", "-t", "0", "3", "10000", "-rot"])
        .output()
        .unwrap();
    assert!(
        conv.status.success(),
        "dump2vtk failed: {}",
        String::from_utf8_lossy(&conv.stderr)
    );
    for k in 0..3 {
        let vtu = std::fs::read_to_string(dir.path().join(format!("vtk_{k}.vtu")))
            .expect("dump2vtk wrote the frame");
        assert!(
            vtu.starts_with("<VTKFile type=\"UnstructuredGrid\""),
            "frame {k} is not a VTK UnstructuredGrid"
        );
        assert!(
            vtu.contains("<Piece NumberOfPoints=\"324\""),
            "frame {k} does not hold the 324 particles"
        );
        assert!(
            vtu.trim_end().ends_with("</VTKFile>"),
            "frame {k} is truncated"
        );
        // the first point is particle 0 of our snapshot, at dump2vtk's 6 digits
        let snap = std::fs::read_to_string(dir.path().join(format!("snap_t={}_1.txt", k * 10000)))
            .unwrap();
        let first: Vec<f64> = snap
            .lines()
            .nth(1)
            .unwrap()
            .split_whitespace()
            .take(3)
            .map(|t| t.parse().unwrap())
            .collect();
        let pts = vtu.split("format=\"ascii\">").nth(1).unwrap();
        let p0: Vec<f64> = pts
            .split_whitespace()
            .take(3)
            .map(|t| t.parse().unwrap())
            .collect();
        for c in 0..3 {
            assert!(
                (p0[c] - first[c]).abs() <= 1e-5 * first[c].abs().max(1e-3),
                "frame {k}: point 0 {p0:?} vs snapshot {first:?}"
            );
        }
    }
}
