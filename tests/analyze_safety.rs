//! `esys-rs analyze` and `esys-rs study` on hostile inputs (issue 8, items 2 and 4).
//!
//! - Mutants of a small run folder (the one of `tests/bad_inputs/40_analyze_incomplete_run`,
//!   without its status file): every file truncated, run.json keys removed or given bad values,
//!   numbers in the CSV and snapshot files replaced by NaN, inf, huge or garbled text. analyze must
//!   exit 0 or 1 (never a panic, abort or hang) and a failed analyze must leave no `analysis/`.
//! - A failed analyze keeps the previous analysis byte for byte.
//! - study: a bad spec is refused before any folder is made; a failed run or an interrupt stops
//!   the study, stops the runs still going, and writes no table.

mod common;

use esys_rs::analysis::study::{run_study, StudySpec};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

fn base_run() -> PathBuf {
    common::root().join("tests/bad_inputs/40_analyze_incomplete_run/run")
}

/// A copy of the base run folder (complete: no status file) in a temp dir.
fn stage() -> tempfile::TempDir {
    let t = tempfile::tempdir().unwrap();
    for e in std::fs::read_dir(base_run()).unwrap() {
        let p = e.unwrap().path();
        let name = p.file_name().unwrap();
        if name != "esys-rs.status" {
            std::fs::copy(&p, t.path().join(name)).unwrap();
        }
    }
    t
}

/// `esys-rs analyze DIR` with a time limit; (exit code, stderr). A signal or a hang fails.
fn analyze(dir: &Path) -> (i32, String) {
    let mut child = std::process::Command::new(env!("CARGO_BIN_EXE_esys-rs"))
        .arg("analyze")
        .arg(dir)
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    let t0 = Instant::now();
    loop {
        if let Some(st) = child.try_wait().unwrap() {
            let mut err = String::new();
            std::io::Read::read_to_string(child.stderr.as_mut().unwrap(), &mut err).unwrap();
            let code = st
                .code()
                .unwrap_or_else(|| panic!("killed by a signal: {err}"));
            return (code, err);
        }
        if t0.elapsed() > Duration::from_secs(20) {
            let _ = child.kill();
            panic!("analyze hangs on {}", dir.display());
        }
        std::thread::sleep(Duration::from_millis(5));
    }
}

/// Every file of `dir` (not recursive) with its bytes.
fn files(dir: &Path) -> BTreeMap<String, Vec<u8>> {
    std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.is_file())
        .map(|p| {
            let n = p.file_name().unwrap().to_string_lossy().into_owned();
            (n, std::fs::read(&p).unwrap())
        })
        .collect()
}

/// A mutant: a file of the base folder and its new content.
type Mutant = (String, String, Vec<u8>);

fn truncations(name: &str, text: &[u8], out: &mut Vec<Mutant>) {
    let n = text.len();
    for cut in [0, 1, n / 4, n / 2, 3 * n / 4, n.saturating_sub(10), n - 1] {
        out.push((
            format!("{name} cut at {cut}"),
            name.into(),
            text[..cut].to_vec(),
        ));
    }
}

/// run.json: each key removed, and given each of a set of bad values.
fn json_mutants(text: &str, out: &mut Vec<Mutant>) {
    let obj: serde_json::Map<String, serde_json::Value> = serde_json::from_str(text).unwrap();
    let bad = ["NaN", "-1", "0", "1e300", "\"x\"", "null", "0.5"];
    for key in obj.keys() {
        let mut m = obj.clone();
        m.remove(key);
        out.push((
            format!("run.json without {key}"),
            "run.json".into(),
            serde_json::to_vec(&m).unwrap(),
        ));
        for b in bad {
            let mut m = obj.clone();
            m.insert(key.clone(), serde_json::Value::Null);
            // serde_json cannot hold NaN: splice the raw text in for the null
            let s = serde_json::to_string(&m)
                .unwrap()
                .replace(&format!("\"{key}\":null"), &format!("\"{key}\":{b}"));
            out.push((
                format!("run.json {key} = {b}"),
                "run.json".into(),
                s.into_bytes(),
            ));
        }
    }
}

/// A text file with its k-th number (of every few) replaced by each bad token.
fn token_mutants(name: &str, text: &str, out: &mut Vec<Mutant>) {
    let tokens: Vec<(usize, usize)> = {
        let mut v = Vec::new();
        let mut start = None;
        for (i, c) in text.char_indices() {
            let part = c.is_ascii_digit() || "+-.eE".contains(c);
            match (part, start) {
                (true, None) => start = Some(i),
                (false, Some(s)) => {
                    v.push((s, i));
                    start = None;
                }
                _ => {}
            }
        }
        v
    };
    let step = (tokens.len() / 8).max(1);
    for &(s, e) in tokens.iter().step_by(step) {
        for b in ["nan", "-inf", "1e308", "-3", "x", ""] {
            let t = format!("{}{b}{}", &text[..s], &text[e..]);
            out.push((
                format!("{name} token at {s} = '{b}'"),
                name.into(),
                t.into_bytes(),
            ));
        }
    }
}

#[test]
fn analyze_never_crashes_on_mutants_and_leaves_nothing_when_it_fails() {
    let clean = stage();
    let (code, err) = analyze(clean.path());
    assert_eq!(code, 0, "the base folder must analyse: {err}");
    let base = files(clean.path());
    let mut mutants = Vec::new();
    for (name, bytes) in &base {
        // the .geo reader has its own bad-input catalogue (tests/bad_inputs/0*_geo_*)
        if name.ends_with(".geo") {
            continue;
        }
        truncations(name, bytes, &mut mutants);
        let text = String::from_utf8(bytes.clone()).unwrap();
        if name == "run.json" {
            json_mutants(&text, &mut mutants);
        } else {
            token_mutants(name, &text, &mut mutants);
        }
        let mut garbled = bytes.clone();
        garbled.insert(bytes.len() / 2, 0xff);
        mutants.push((format!("{name} with a 0xff byte"), name.clone(), garbled));
    }
    let (mut ok, mut refused) = (0, 0);
    for (what, file, content) in &mutants {
        let t = stage();
        std::fs::write(t.path().join(file), content).unwrap();
        let (code, err) = analyze(t.path());
        match code {
            0 => {
                assert!(t.path().join("analysis/summary.json").is_file(), "{what}");
                ok += 1;
            }
            1 => {
                assert!(err.contains("error"), "{what}: {err}");
                assert!(
                    !t.path().join("analysis").exists(),
                    "{what}: left analysis/"
                );
                refused += 1;
            }
            c => panic!("{what}: exit {c}: {err}"),
        }
    }
    eprintln!(
        "{} mutants: {ok} analysed, {refused} refused with an error, 0 crashes",
        mutants.len()
    );
    assert!(mutants.len() >= 300 && refused > 100, "{ok} {refused}");
}

#[test]
fn a_failed_analyze_keeps_the_earlier_analysis() {
    let t = stage();
    assert_eq!(analyze(t.path()).0, 0);
    let before = files(&t.path().join("analysis"));
    let p = t.path().join("energy.csv");
    let text = std::fs::read_to_string(&p).unwrap();
    std::fs::write(&p, text.replacen("2129,", "2129,x", 1)).unwrap();
    let (code, err) = analyze(t.path());
    assert_eq!(code, 1, "{err}");
    assert!(err.contains("energy.csv:3:"), "{err}");
    assert_eq!(files(&t.path().join("analysis")), before);
}

#[test]
fn analyze_refuses_a_run_still_marked_running() {
    let t = stage();
    std::fs::write(
        t.path().join("esys-rs.status"),
        "esys-rs run status: running\n",
    )
    .unwrap();
    let (code, err) = analyze(t.path());
    assert_eq!(code, 1);
    assert!(
        err.starts_with("error: ") && err.contains("did not finish"),
        "{err}"
    );
    assert!(!t.path().join("analysis").exists());
}

/// A small, fast study spec (the packer is the only real work before the runs start).
fn small_spec(exe: &Path) -> StudySpec {
    let mut s = StudySpec::preset("quick").unwrap();
    s.aspect_ratios = vec![2.0];
    s.series = vec!["T1".into(), "T2".into()];
    s.area = 1.0e-4;
    s.exe = Some(exe.to_path_buf());
    s
}

fn deck() -> PathBuf {
    common::root().join("esys_scripts/column_collapse/collapse.py")
}

/// One test, as the interrupt flag it sets is global to this test process.
#[test]
fn study_refuses_bad_specs_and_stops_on_a_failed_run_or_an_interrupt() {
    let t = tempfile::tempdir().unwrap();
    let exe = PathBuf::from(env!("CARGO_BIN_EXE_esys-rs"));
    let out = t.path().join("study");
    type Change = fn(&mut StudySpec);
    let cases: [(&str, Change); 5] = [
        ("jobs must lie in 1..=64, found 0", |s| s.jobs = 0),
        (
            "each aspect ratio must be a finite number > 0, found NaN",
            |s| s.aspect_ratios = vec![f64::NAN],
        ),
        ("the area must be a finite number > 0, found -1", |s| {
            s.area = -1.0
        }),
        ("unknown series 'T4'", |s| s.series = vec!["T4".into()]),
        ("more than the limit of 1e7", |s| s.area = 1.0e3),
    ];
    for (want, change) in cases {
        let mut s = small_spec(&exe);
        change(&mut s);
        let e = run_study(&s, &deck(), &out, true).unwrap_err().to_string();
        assert!(e.contains(want), "{e}");
        assert!(!out.exists(), "{want}: a refused study made its folder");
    }

    // a run that fails stops the study: no table, no figures
    let e = run_study(&small_spec(Path::new("/bin/false")), &deck(), &out, true)
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("study stopped: the T") && e.contains("failed"),
        "{e}"
    );
    assert!(!out.join("study.md").exists());

    // an interrupt stops the runs still going (here: a script that would sleep for a minute)
    let script = t.path().join("slow-run.sh");
    std::fs::write(&script, "#!/bin/sh\necho $$ > pid\nexec sleep 60\n").unwrap();
    std::fs::set_permissions(&script, std::os::unix::fs::PermissionsExt::from_mode(0o755)).unwrap();
    let out2 = t.path().join("study2");
    std::thread::spawn(|| {
        std::thread::sleep(Duration::from_secs(2));
        esys_rs::interrupt::request(15);
    });
    let t0 = Instant::now();
    let e = run_study(&small_spec(&script), &deck(), &out2, true)
        .unwrap_err()
        .to_string();
    assert!(e.contains("study interrupted by SIGTERM"), "{e}");
    assert!(t0.elapsed() < Duration::from_secs(30));
    assert!(!out2.join("study.md").exists());
    for run in ["T1_a2.00", "T2_a2.00"] {
        let pid = std::fs::read_to_string(out2.join(run).join("pid")).unwrap();
        let alive = Path::new(&format!("/proc/{}", pid.trim())).exists();
        assert!(
            !alive,
            "{run}: its run process {} is still alive",
            pid.trim()
        );
    }
}
