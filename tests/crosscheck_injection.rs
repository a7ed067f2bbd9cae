//! The cross-checker takes case files from anyone: no string of a case becomes code in a generated
//! input, a path outside reference_data/, or markup in a report. Payloads in the case name are
//! refused with a located message; payloads in free text (the description, tolerance names, the
//! `.geo` file's name) are kept out of every generated input, which are then run for real in each
//! installed code and leave no payload file behind; stored metric names are escaped in the
//! reports; a run over its time limit is killed and marked incomplete.

mod common;

use esys_rs::crosscheck::{case::Case, check_case, codes};
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// Payloads that would run as code if pasted after a comment or into a string literal.
const PAYLOADS: &[&str] = &[
    "x\nimport os; open('PWNED', 'w')",
    "x\rimport os;os.system('touch PWNED')",
    "x\nshell touch PWNED",
    "x\r\nshell touch PWNED",
    "x'\nopen('PWNED','w')#",
    "x\"; open(\"PWNED\",\"w\"); \"",
    "x\\\nopen('PWNED','w')",
    "$(touch PWNED)",
    "x`touch PWNED`",
];

/// A TOML basic string holding `s`.
fn toml_str(s: &str) -> String {
    let mut o = String::from("\"");
    for c in s.chars() {
        match c {
            '"' => o.push_str("\\\""),
            '\\' => o.push_str("\\\\"),
            '\n' => o.push_str("\\n"),
            '\r' => o.push_str("\\r"),
            c if c.is_control() => o.push_str(&format!("\\u{:04X}", c as u32)),
            c => o.push(c),
        }
    }
    o.push('"');
    o
}

/// A two-particle case (the oblique collision, 40 steps) with the given top-level lines.
fn case_text(name: &str, top: &str) -> String {
    format!(
        "name = {}\n{top}\nkind = \"pair\"\ncodes = [\"esys-rs\", \"esys-particle\", \"liggghts\", \"yade\"]\n{}\n[physics]\nkn = 3.0e5\nmu = 0.5774\nrho = 2650.0\ndt = 1.0e-7\nnsteps = 40\nevery = 2\ndomain = [-0.005, 0.007, -0.005, 0.005]\n\n[initial]\nvelocities = [[0, 1.0, 0.0, 0.0]]\n",
        toml_str(name),
        if top.contains("geo =") { "" } else { "geo = \"pair.geo\"" }
    )
}

/// A temporary folder holding `case.toml` and the pair's `.geo` (as `pair.geo` and `geo_name`).
fn stage(text: &str, geo_name: &str) -> (tempfile::TempDir, PathBuf) {
    let dir = tempfile::tempdir().unwrap();
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let geo = std::fs::read(root.join("compare/cases/two_oblique.geo")).unwrap();
    std::fs::write(dir.path().join("pair.geo"), &geo).unwrap();
    std::fs::write(dir.path().join(geo_name), &geo).unwrap();
    let p = dir.path().join("case.toml");
    std::fs::write(&p, text).unwrap();
    (dir, p)
}

/// Every file under `dir`, sorted.
fn files(dir: &Path) -> Vec<PathBuf> {
    common::files_deep(dir)
        .into_keys()
        .map(|rel| dir.join(rel))
        .collect()
}

fn assert_no_pwned(dir: &Path) {
    let bad: Vec<_> = files(dir)
        .into_iter()
        .filter(|p| p.to_string_lossy().contains("PWNED"))
        .collect();
    assert!(bad.is_empty(), "a payload ran: {bad:?}");
}

fn esys_rs(dir: &Path, args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_esys-rs"))
        .current_dir(dir)
        .args(args)
        .output()
        .unwrap()
}

#[test]
fn case_names_carrying_code_are_refused_with_a_located_message() {
    for p in PAYLOADS {
        let (dir, path) = stage(&case_text(p, ""), "pair.geo");
        let e = check_case(&path).unwrap_err();
        assert!(
            e.contains("case.toml:1:8: error: the case name"),
            "{p:?}: {e}"
        );
        assert!(e.contains("it must be letters, digits"), "{p:?}: {e}");
        assert!(
            !e.contains('\n') && !e.contains('\r'),
            "{p:?}: raw control character in {e:?}"
        );
        let o = esys_rs(dir.path(), &["compare", "case.toml", "--out", "out"]);
        assert!(!o.status.success());
        assert!(!dir.path().join("out").exists(), "{p:?}: --out created");
        assert_no_pwned(dir.path());
    }
}

#[test]
fn traversal_and_odd_names_are_refused() {
    for name in [
        "../x",
        "/tmp/x",
        "a/../../b",
        "..",
        ".",
        ".hidden",
        "-rf",
        "a..b",
        "",
        "a b",
        "a\u{0}b",
        "caf\u{e9}",
        "a\\b",
    ] {
        let (_dir, path) = stage(&case_text(name, ""), "pair.geo");
        let e = check_case(&path).unwrap_err();
        assert!(e.contains(":1:8: error: the case name"), "{name:?}: {e}");
    }
    let long = "a".repeat(65);
    let (_dir, path) = stage(&case_text(&long, ""), "pair.geo");
    assert!(check_case(&path).unwrap_err().contains("longer than 64"));
    let (_dir, path) = stage(&case_text(&"a".repeat(64), ""), "pair.geo");
    check_case(&path).unwrap();
}

#[test]
fn payloads_in_string_fields_are_refused() {
    for p in PAYLOADS {
        let plain = case_text("ok", "");
        let geo = toml_str(&format!("{p}.geo"));
        for (text, want) in [
            (
                plain.replace("kind = \"pair\"", &format!("kind = {}", toml_str(p))),
                &["case.toml:3:8: error: kind must be"][..],
            ),
            (
                case_text("ok", &format!("analytic = {}", toml_str(p))),
                &["case.toml:2:12: error: analytic must be"][..],
            ),
            (
                plain.replace("geo = \"pair.geo\"", &format!("geo = {geo}")),
                &[
                    "case.toml:5:7: error: geo must be the path of a .geo file",
                    ".geo: cannot read: No such file",
                ][..],
            ),
            (
                plain.replace(
                    "codes = [\"esys-rs\", \"esys-particle\", \"liggghts\", \"yade\"]",
                    &format!("codes = [{}]", toml_str(p)),
                ),
                &["case.toml:4:9: error: unknown code"][..],
            ),
        ] {
            let (dir, path) = stage(&text, "pair.geo");
            let e = check_case(&path).unwrap_err();
            assert!(want.iter().any(|w| e.contains(w)), "{p:?}: {e}");
            assert!(
                !e.contains('\n') && !e.contains('\r'),
                "{p:?}: raw control character in {e:?}"
            );
            assert_no_pwned(dir.path());
        }
    }
}

/// A case whose free text carries every payload: the description, a tolerance name, and the
/// `.geo` file's name (a legal file name with quotes and `$`).
fn free_text_case() -> (tempfile::TempDir, PathBuf) {
    let geo = "it's \"$(touch GEO)\".geo";
    let top = format!(
        "description = {}\ngeo = {}",
        toml_str(&PAYLOADS.join(" ")),
        toml_str(geo)
    );
    let text = format!(
        "{}\n[tolerance]\n{} = 0.5\n",
        case_text("free_text", &top),
        toml_str("<script>x</script>\nshell touch PWNED")
    );
    stage(&text, geo)
}

#[test]
fn free_text_never_reaches_a_generated_input() {
    let (dir, path) = free_text_case();
    let summary = check_case(&path).unwrap();
    assert!(
        summary.contains("case free_text (pair): 2 particles"),
        "{summary}"
    );
    let (case, cdir) = Case::load(&path).unwrap();
    let parts = codes::particles(&case, &cdir).unwrap();
    let inputs = codes::all_inputs(&case, &parts).unwrap();
    let made: Vec<(&str, &str)> = inputs.iter().map(|(c, f, _)| (c.as_str(), *f)).collect();
    for want in [
        ("esys-rs", "deck.py"),
        ("esys-particle", "deck.py"),
        ("liggghts", "in.case"),
        ("liggghts", "data.case"),
        ("yade", "case.py"),
        ("yade", "particles.csv"),
    ] {
        assert!(made.contains(&want), "{want:?} not generated: {made:?}");
    }
    for (code, file, text) in &inputs {
        for bad in ["PWNED", "import os", "shell", "<script>", "it's", "$("] {
            assert!(!text.contains(bad), "{code} {file} holds {bad:?}");
        }
    }
    // check_case wrote nothing
    assert_eq!(files(dir.path()).len(), 3);
}

#[test]
fn generated_inputs_run_in_every_installed_code_and_no_payload_runs() {
    let (dir, _path) = free_text_case();
    let o = esys_rs(dir.path(), &["compare", "case.toml", "--out", "out"]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(o.status.code().is_some(), "killed: {err}");
    let out = dir.path().join("out");
    // esys-rs always runs; the peers run where installed (no stored reference for this case)
    for (code, bin, input) in [
        ("esys-rs", None, "deck.py"),
        ("esys-particle", Some("esysparticle"), "deck.py"),
        ("liggghts", Some("liggghts"), "in.case"),
        ("yade", Some("yade"), "case.py"),
    ] {
        if bin.is_some_and(|b| codes::which(b).is_none()) {
            eprintln!("{code} is not installed: its input was only generated");
            continue;
        }
        let d = out.join(code);
        assert!(d.join(input).exists(), "{code}: no {input}: {err}");
        let status = std::fs::read_to_string(d.join("esys-rs.status")).unwrap();
        assert!(
            status.starts_with("esys-rs run status: complete"),
            "{code}: {status}"
        );
    }
    assert_no_pwned(dir.path());
    let html = std::fs::read_to_string(out.join("report.html")).unwrap();
    let md = std::fs::read_to_string(out.join("report.md")).unwrap();
    assert!(
        !html.contains("open('PWNED'") && !html.contains("<script>"),
        "{html}"
    );
    assert!(
        !md.contains("\nimport os") && !md.contains("\nshell"),
        "{md}"
    );
}

/// `compare case.toml` in `dir` with esys-rs's stored reference (`dir/reference_data/`).
fn compare_stored_esys_rs(dir: &Path) -> Output {
    let args = "compare case.toml --out out --codes esys-rs --stored esys-rs";
    esys_rs(dir, &args.split(' ').collect::<Vec<_>>())
}

#[test]
fn stored_metric_names_are_escaped_in_the_reports() {
    let (dir, _path) = stage(&case_text("escaped", ""), "pair.geo");
    let rd = dir.path().join("reference_data/esys-rs/escaped");
    std::fs::create_dir_all(&rd).unwrap();
    std::fs::write(
        rd.join("metrics.json"),
        r#"{"version": "<b>1</b>", "command": "a | b `c` <i>", "wall_s": 1.0, "particle_steps_per_s": 1.0, "source": "x", "metrics": {"<script>alert(1)</script>": 1.0, "a|b\nc": 2.0}}"#,
    )
    .unwrap();
    std::fs::write(
        rd.join("series.json"),
        r#"{"scalars": {}, "series": {"<script>s</script>": [[0.0, 1.0], [1.0, 2.0]]}}"#,
    )
    .unwrap();
    let o = compare_stored_esys_rs(dir.path());
    assert!(o.status.code().is_some());
    let out = dir.path().join("out");
    let html = std::fs::read_to_string(out.join("report.html")).unwrap();
    assert!(!html.contains("<script>") && !html.contains("<b>1") && !html.contains("<i>"));
    assert!(
        html.contains("&lt;script&gt;alert(1)&lt;/script&gt;"),
        "{html}"
    );
    let md = std::fs::read_to_string(out.join("report.md")).unwrap();
    assert!(!md.contains("<script>") && !md.contains("<i>"), "{md}");
    assert!(md.contains("&lt;script&gt;alert(1)&lt;/script&gt;"), "{md}");
    assert!(md.contains("a\\|b c"), "{md}");
    assert!(md.contains("a \\| b \\`c\\`"), "{md}");
}

#[test]
fn a_reference_folder_that_leads_outside_reference_data_is_refused() {
    let (dir, _path) = stage(&case_text("linked", ""), "pair.geo");
    let elsewhere = dir.path().join("elsewhere");
    std::fs::create_dir_all(&elsewhere).unwrap();
    std::fs::write(elsewhere.join("metrics.json"), "{}").unwrap();
    std::fs::create_dir_all(dir.path().join("reference_data/esys-rs")).unwrap();
    std::os::unix::fs::symlink(&elsewhere, dir.path().join("reference_data/esys-rs/linked"))
        .unwrap();
    let o = compare_stored_esys_rs(dir.path());
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(!o.status.success());
    assert!(
        err.contains("a stored reference must stay inside reference_data/"),
        "{err}"
    );
}

#[test]
fn a_run_over_its_time_limit_is_killed_and_marked_incomplete() {
    let text = case_text("slow", "time_limit = 0.3")
        .replace("nsteps = 40", "nsteps = 900000000")
        .replace("every = 2", "every = 100000000")
        .replace("velocities = [[0, 1.0, 0.0, 0.0]]", "velocities = []");
    let (dir, _path) = stage(&text, "pair.geo");
    let t0 = std::time::Instant::now();
    let o = esys_rs(
        dir.path(),
        &["compare", "case.toml", "--out", "out", "--codes", "esys-rs"],
    );
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(!o.status.success());
    assert!(
        err.contains(
            "esys-rs: still running after its time limit of 0.3 s; its processes were killed"
        ),
        "{err}"
    );
    assert!(t0.elapsed().as_secs_f64() < 30.0);
    let status = std::fs::read_to_string(dir.path().join("out/esys-rs/esys-rs.status")).unwrap();
    assert!(
        status.starts_with("esys-rs run status: incomplete: esys-rs: still running"),
        "{status}"
    );
    // and --reuse refuses that folder
    let o = esys_rs(
        dir.path(),
        &[
            "compare",
            "case.toml",
            "--out",
            "out2",
            "--codes",
            "esys-rs",
            "--reuse",
            "out",
        ],
    );
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        err.contains("--reuse: out/esys-rs: the run in this folder is incomplete"),
        "{err}"
    );
    assert!(!dir.path().join("out2").exists());
}

/// A small deterministic generator (xorshift), so a failure names a reproducible mutant.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        self.0
    }

    fn below(&mut self, n: usize) -> usize {
        (self.next() % n.max(1) as u64) as usize
    }
}

/// One mutant of a case file: a value swapped for an odd one, a line dropped or doubled, a byte
/// changed, or the text cut short.
fn mutate(text: &str, rng: &mut Rng) -> String {
    const ODD: &[&str] = &[
        "0",
        "-1",
        "nan",
        "inf",
        "-inf",
        "1e308",
        "-1e-308",
        "9223372036854775807",
        "-9223372036854775808",
        "0.5",
        "1e30",
        "\"x\"",
        "[]",
        "[[]]",
        "{}",
        "[[1e300, 1, 1, 1]]",
    ];
    let mut lines: Vec<String> = text.lines().map(String::from).collect();
    if lines.is_empty() {
        return String::new();
    }
    let k = rng.below(lines.len());
    match rng.below(5) {
        0 => {
            if let Some((key, _)) = lines[k].split_once('=') {
                lines[k] = format!("{key}= {}", ODD[rng.below(ODD.len())]);
            }
        }
        1 => {
            lines.remove(k);
        }
        2 => {
            let l = lines[k].clone();
            lines.insert(k, l);
        }
        3 => {
            let mut b = lines[k].clone().into_bytes();
            if !b.is_empty() {
                let i = rng.below(b.len());
                let pool = b"0-.e[]\"=\n\r\\ #9";
                b[i] = pool[rng.below(pool.len())];
            }
            lines[k] = String::from_utf8_lossy(&b).into_owned();
        }
        _ => {
            let all = lines.join("\n");
            let mut cut = rng.below(all.len());
            while !all.is_char_boundary(cut) {
                cut -= 1;
            }
            return all[..cut].to_string();
        }
    }
    lines.join("\n") + "\n"
}

#[test]
fn check_case_never_panics_on_mutated_case_files_and_writes_nothing() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("compare/cases");
    let dir = tempfile::tempdir().unwrap();
    let seeds: Vec<String> = [
        "two_normal",
        "two_oblique",
        "two_oblique_rolling",
        "column_tiny",
    ]
    .iter()
    .map(|n| std::fs::read_to_string(root.join(format!("{n}.toml"))).unwrap())
    .collect();
    for geo in ["two_normal.geo", "two_oblique.geo", "column_tiny.geo"] {
        std::fs::copy(root.join(geo), dir.path().join(geo)).unwrap();
    }
    let path = dir.path().join("mutant.toml");
    let mut rng = Rng(0x9E37_79B9_7F4A_7C15);
    let (mut ok, mut refused) = (0, 0);
    // more with XCHECK_MUTANTS=N (a longer hunt by hand)
    let n: usize = std::env::var("XCHECK_MUTANTS")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(3000);
    for i in 0..n {
        let mut text = seeds[i % seeds.len()].clone();
        for _ in 0..1 + rng.below(3) {
            text = mutate(&text, &mut rng);
        }
        std::fs::write(&path, &text).unwrap();
        match std::panic::catch_unwind(|| check_case(&path)) {
            Ok(Ok(_)) => ok += 1,
            Ok(Err(e)) => {
                assert!(
                    e.contains("mutant.toml"),
                    "mutant {i}: unlocated error {e}\n{text}"
                );
                refused += 1;
            }
            Err(_) => panic!("mutant {i} panicked:\n{text}"),
        }
    }
    eprintln!("{n} mutants: {ok} accepted, {refused} refused with a located error, 0 panics");
    assert!(ok > n / 30 && refused > n / 3, "ok {ok}, refused {refused}");
    assert_eq!(files(dir.path()).len(), 4, "check_case wrote a file");
}

/// `f` with one mutation: emptied, cut short, a byte changed, a line dropped or doubled.
fn garble(text: &[u8], rng: &mut Rng) -> Vec<u8> {
    let mut b = text.to_vec();
    let n = b.len();
    match rng.below(5) {
        0 => b.clear(),
        1 => b.truncate(rng.below(n)),
        2 if n > 0 => {
            let pool = b"0-.e\n nan inf x";
            b[rng.below(n)] = pool[rng.below(pool.len())];
        }
        _ => {
            let s = String::from_utf8_lossy(text).into_owned();
            let mut lines: Vec<&str> = s.lines().collect();
            if !lines.is_empty() {
                let k = rng.below(lines.len());
                if rng.below(2) == 0 {
                    lines.remove(k);
                } else {
                    lines.insert(k, lines[k]);
                }
            }
            b = (lines.join("\n") + "\n").into_bytes();
        }
    }
    b
}

#[test]
fn garbled_reused_outputs_give_errors_not_panics() {
    let (dir, path) = stage(&case_text("reused", ""), "pair.geo");
    let o = esys_rs(
        dir.path(),
        &[
            "compare",
            "case.toml",
            "--out",
            "run",
            "--codes",
            "esys-rs,liggghts,yade",
        ],
    );
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let (case, cdir) = Case::load(&path).unwrap();
    let parts = codes::particles(&case, &cdir).unwrap();
    let mut rng = Rng(0x2545_F491_4F6C_DD1D);
    for code in ["esys-rs", "liggghts", "yade"] {
        let run = dir.path().join("run").join(code);
        if !run.exists() {
            continue; // not installed: its stored reference was used
        }
        let peer = codes::peer(code, Path::new("esys-rs")).unwrap();
        let whole = codes::reuse(peer.as_ref(), &case, &parts, &run).unwrap();
        assert!(
            whole.is_some(),
            "{code}: the complete run does not read back"
        );
        let outputs: Vec<PathBuf> = files(&run)
            .into_iter()
            .filter(|p| p.extension().is_some_and(|e| e == "dat" || e == "txt"))
            .collect();
        assert!(!outputs.is_empty());
        let (mut read, mut refused) = (0, 0);
        for _ in 0..300 {
            let f = &outputs[rng.below(outputs.len())];
            let original = std::fs::read(f).unwrap();
            std::fs::write(f, garble(&original, &mut rng)).unwrap();
            let r = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
                codes::reuse(peer.as_ref(), &case, &parts, &run).and_then(|r| {
                    r.map(|r| esys_rs::crosscheck::measure(&case, &r.frames))
                        .transpose()
                })
            }));
            std::fs::write(f, &original).unwrap();
            match r {
                Ok(Ok(_)) => read += 1,
                Ok(Err(_)) => refused += 1,
                Err(_) => panic!("{code}: garbled {} panicked", f.display()),
            }
        }
        eprintln!("{code}: 300 garbled outputs: {read} read, {refused} refused");
        assert!(refused > 0, "{code}: no garbled output was refused");
    }
}
