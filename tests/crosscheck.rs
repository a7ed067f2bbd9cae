//! The cross-checker on its small cases (compare/cases/), all four codes: two-particle collisions
//! (head-on against the analytic solution; oblique with friction; oblique with rolling resistance,
//! where ESyS-Particle has no rolling law) and a ~500-grain column. `esys-rs compare` exits 0 only
//! when every check passes, including the comparison with the stored reference outputs of
//! reference_data/<code>/<case>/. A peer code that is not installed is replaced by its stored
//! reference, with a message.

use std::path::Path;
use std::process::Command;

fn compare(case: &str) -> (bool, String, tempfile::TempDir) {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let out = tempfile::tempdir().unwrap();
    let o = Command::new(env!("CARGO_BIN_EXE_esys-rs"))
        .current_dir(root)
        .args(["compare", &format!("compare/cases/{case}.toml"), "--out"])
        .arg(out.path())
        .output()
        .unwrap();
    let text = format!(
        "{}{}",
        String::from_utf8_lossy(&o.stdout),
        String::from_utf8_lossy(&o.stderr)
    );
    (o.status.success(), text, out)
}

fn check(case: &str) {
    let (ok, text, out) = compare(case);
    assert!(ok, "{case}:\n{text}");
    for f in ["report.html", "report.md", "summary.json"] {
        assert!(out.path().join(f).exists(), "{case}: no {f}");
    }
    let s: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.path().join("summary.json")).unwrap())
            .unwrap();
    assert_eq!(s["case"], case);
    assert!(!s["checks"].as_array().unwrap().is_empty());
    let html = std::fs::read_to_string(out.path().join("report.html")).unwrap();
    assert!(html.contains("<svg") && html.contains("</html>"));
}

#[test]
fn two_particle_head_on_matches_the_analytic_solution_in_all_codes() {
    check("two_normal");
}

#[test]
fn two_particle_oblique_friction_agrees_across_codes() {
    check("two_oblique");
}

#[test]
fn two_particle_rolling_resistance_agrees_across_codes() {
    check("two_oblique_rolling");
}

#[test]
fn small_column_agrees_across_codes() {
    check("column_tiny");
}

#[test]
fn a_bad_case_file_names_file_line_and_column() {
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("bad.toml");
    std::fs::write(&p, "name = \"x\"\nkind = \"pair\"\ncodes = [\"esys-rs\"]\ngeo = \"a.geo\"\n[physics]\nkn = \"stiff\"\n").unwrap();
    let o = Command::new(env!("CARGO_BIN_EXE_esys-rs"))
        .args(["compare"])
        .arg(&p)
        .arg("--out")
        .arg(dir.path().join("out"))
        .output()
        .unwrap();
    assert!(!o.status.success());
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.contains("bad.toml:6:6: error:"), "{err}");
    assert!(!dir.path().join("out").exists());
}

/// In-process: the interrupt flag (set by SIGINT/SIGTERM once `interrupt::install` ran) stops a
/// running code at once, kills its process group and marks its folder incomplete. The flag is
/// process-wide and never cleared, which is harmless here: every other test of this file runs
/// the cross-checker as a child process.
#[test]
fn an_interrupt_kills_the_running_code_and_marks_it_incomplete() {
    let dir = tempfile::tempdir().unwrap();
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let case = std::fs::read_to_string(root.join("compare/cases/two_oblique.toml"))
        .unwrap()
        .replace("name = \"two_oblique\"", "name = \"interrupted\"")
        .replace(
            "geo = \"two_oblique.geo\"",
            &format!("geo = {:?}", root.join("compare/cases/two_oblique.geo")),
        )
        .replace("nsteps = 400", "nsteps = 900000000")
        .replace("every = 2", "every = 100000000")
        .replace("velocities = [[0, 1.0, 0.0, 0.0]]", "velocities = []");
    let path = dir.path().join("case.toml");
    std::fs::write(&path, case).unwrap();
    let exe = Path::new(env!("CARGO_BIN_EXE_esys-rs"));
    let only = vec!["esys-rs".to_string()];
    let o = esys_rs::crosscheck::Options {
        esys_rs_exe: exe,
        repo_root: dir.path(),
        store_reference: false,
        reuse: &[],
        only: Some(&only),
        stored: &[],
        time_limit_s: Some(600.0),
    };
    std::thread::spawn(|| {
        std::thread::sleep(std::time::Duration::from_millis(1500));
        esys_rs::interrupt::request(libc::SIGINT);
    });
    let t0 = std::time::Instant::now();
    let e = esys_rs::crosscheck::run_case(&path, &dir.path().join("out"), &o).unwrap_err();
    assert!(t0.elapsed().as_secs() < 60, "not stopped promptly");
    assert_eq!(
        e,
        "esys-rs: stopped by SIGINT (Ctrl-C); its processes were killed"
    );
    let status = std::fs::read_to_string(dir.path().join("out/esys-rs/esys-rs.status")).unwrap();
    assert!(
        status.starts_with("esys-rs run status: incomplete: esys-rs: stopped by SIGINT"),
        "{status}"
    );
}
