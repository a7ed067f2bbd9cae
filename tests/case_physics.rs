//! The CASE.md "physics" column (../shared/bench/CASE.md: 5058 particles from the shared settled
//! packing, a = 2, Kn = 6e3 N/m, beta = 1, eta = 0.1, no damping, to T ~ 7) run by the main job's
//! deck: run-out, deposit height and dissipated fraction within 5 % of LIGGGHTS 3.8.0 and
//! YADE 2023.02a on the same packing (reference_data/{liggghts,yade}/column_physics, PROVENANCE.md).

use std::path::Path;
use std::process::Command;

/// (Lf - Li)/Li, Hf (m), E_diss/E0 from a peer's summary.txt.
fn peer(code: &str) -> (f64, f64, f64) {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(
        root.join(format!("reference_data/{code}/column_physics/summary.txt")),
    )
    .unwrap();
    let after = |key: &str| -> f64 {
        let s = &text[text.find(key).unwrap() + key.len()..];
        let s = s.trim_start_matches([' ', '=']);
        s.split_whitespace().next().unwrap().parse().unwrap()
    };
    (
        after("(Lf-Li)/Li ="),
        after("2 mm bins) ="),
        after("E_diss/E0 ="),
    )
}

#[test]
fn physics_column_within_5_percent_of_liggghts_and_yade() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let dir = tempfile::tempdir().unwrap();
    for f in ["collapse.py", "small_settled.geo"] {
        std::fs::copy(
            root.join("esys_scripts/column_collapse").join(f),
            dir.path().join(f),
        )
        .unwrap();
    }
    let exe = env!("CARGO_BIN_EXE_esys-rs");
    let out = Command::new(exe)
        .current_dir(dir.path())
        .args(["run", "--quiet", "collapse.py"])
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let s = esys_rs::analysis::column::analyze(dir.path()).unwrap();
    assert!(s.t_rest.is_some(), "not at rest");
    for code in ["liggghts", "yade"] {
        let (runout, hf, ediss) = peer(code);
        for (what, ours, theirs) in [
            ("(Lf-Li)/Li", s.runout_normalised, runout),
            ("Hf", s.hf, hf),
            ("E_diss/E0", s.ediss_fraction, ediss),
        ] {
            let rel = (ours - theirs).abs() / theirs;
            assert!(
                rel < 0.05,
                "{what}: esys-rs {ours} vs {code} {theirs} ({:.1} %)",
                100.0 * rel
            );
        }
    }
}
