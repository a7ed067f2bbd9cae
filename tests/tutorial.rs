//! ESyS-Particle's own tutorial, deck by deck, unchanged: the decks are rebuilt from the PDF that
//! Debian's esys-particle installs (`esys_scripts/tutorial/extract_tutorial.py`, through
//! poppler's `pdftotext`; the decks are ESyS's documentation and are not stored here), and
//! esys-rs's outputs are compared with real ESyS's (`reference_data/esys/tutorial/`, made by
//! `esys_scripts/tutorial/make_tutorial_reference.sh`, provenance beside it). What the other
//! decks give against ESyS (the slopes and the hopper, chaotic from their packings' last bits)
//! is in reference_data/esys/findings/tutorial_rerun.md.

mod common;

use std::path::{Path, PathBuf};
use std::process::Command;

const PDF: &str = "/usr/share/doc/esys-particle/Doc/Tutorial/ESyS-Particle_Tutorial.pdf.gz";

/// Every listing of the tutorial's Appendix A with the FNV-1a 64 hash of its text as the
/// extractor rebuilt it from Debian's PDF with poppler 22.12 (2026-12-25): a PDF or poppler that
/// lays the listings out otherwise fails here, not later in a deck.
const LISTINGS: [(&str, u64); 21] = [
    ("POVsnaps.py", 0x441683fa60898490),
    ("ServoWallLoader.py", 0x29f9f3380c859b5b),
    ("WallLoader.py", 0x07032fcb276d06b5),
    ("bingle.py", 0xb45b09bc7eec1f72),
    ("bingle_Runnable.py", 0xe30ab720fe988be6),
    ("bingle_chk.py", 0x580dbc5f6d28503d),
    ("bingle_output.py", 0x6f124d231621688b),
    ("bingle_vis.py", 0x290d85d80dba7923),
    ("cluster_box.py", 0xc7977cd2ca33f5de),
    ("floorMesh.msh", 0xc2c8656219537c3c),
    ("gravity.py", 0x0566a69da795f3f7),
    ("gravity_cube.py", 0x5f92b2c15f6f4268),
    ("hopper_flow.py", 0x18fbf430249995fd),
    ("rot_compress.py", 0xdbf80ae44d0a4f1f),
    ("shearcell.py", 0xd218b7825c77e2f6),
    ("simple_box.py", 0xef3e9042de487367),
    ("slope_fail.py", 0x06d8a5fb8b9ad60b),
    ("slope_friction.py", 0x498746cc9d1ea054),
    ("slope_friction_floor.py", 0xa21080d297510bd8),
    ("slope_friction_walls.py", 0x785d627d62ce278c),
    ("smooth_box.py", 0xbfcabc4b78e0492b),
];

fn fnv1a(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf29ce484222325, |h, &b| {
        (h ^ u64::from(b)).wrapping_mul(0x100000001b3)
    })
}

/// The tutorial's listings, extracted into a fresh folder.
fn listings() -> tempfile::TempDir {
    let dir = tempfile::tempdir().unwrap();
    let script = common::root().join("esys_scripts/tutorial/extract_tutorial.py");
    let out = Command::new("python3")
        .arg(&script)
        .arg(PDF)
        .arg(dir.path())
        .output()
        .expect("python3 runs (CI installs it, and poppler-utils, in .ci/run)");
    assert!(
        out.status.success(),
        "extract_tutorial.py failed (needs esys-particle's PDF and pdftotext):\n{}",
        String::from_utf8_lossy(&out.stderr)
    );
    dir
}

/// A folder holding `deck` and the listings it needs beside it.
fn stage(all: &Path, deck: &str, with: &[&str]) -> tempfile::TempDir {
    let dir = tempfile::tempdir().unwrap();
    for f in std::iter::once(&deck).chain(with) {
        std::fs::copy(all.join(f), dir.path().join(f)).unwrap();
    }
    dir
}

/// `esys-rs check deck` in `dir`.
fn check(dir: &Path, deck: &str) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_esys-rs"))
        .current_dir(dir)
        .args(["check", deck])
        .output()
        .unwrap()
}

fn reference(case: &str) -> PathBuf {
    common::root()
        .join("reference_data/esys/tutorial")
        .join(case)
}

#[test]
fn the_listings_are_rebuilt_and_every_simulation_deck_checks() {
    let all = listings();
    for (name, hash) in LISTINGS {
        let text =
            std::fs::read(all.path().join(name)).unwrap_or_else(|_| panic!("{name} not extracted"));
        assert_eq!(
            fnv1a(&text),
            hash,
            "{name} extracted otherwise than on 2026-12-25"
        );
    }
    // the simulation decks (the GenGeo scripts need GenGeo's module, not the deck language);
    // the two bonded ones wait for the bonds issue and say so
    let decks = [
        "bingle.py",
        "bingle_output.py",
        "bingle_chk.py",
        "bingle_vis.py",
        "bingle_Runnable.py",
        "gravity.py",
        "slope_fail.py",
        "slope_friction.py",
        "slope_friction_floor.py",
        "slope_friction_walls.py",
        "hopper_flow.py",
        "shearcell.py",
    ];
    for deck in decks {
        common::check_ok(&check(all.path(), deck), &format!("check {deck}"));
    }
    for (deck, law) in [
        ("gravity_cube.py", "NRotBondPrms"),
        ("rot_compress.py", "BrittleBeamPrms"),
    ] {
        let out = check(all.path(), deck);
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(
            !out.status.success()
                && err.contains(&format!(
                    "{law} is part of ESyS-Particle 2.3.5 but not implemented in esys-rs yet"
                )),
            "{deck}: {err}"
        );
    }
}

#[test]
fn bingle_output_prints_esys_s_lines() {
    let all = listings();
    let dir = stage(all.path(), "bingle_output.py", &[]);
    let out = common::run(dir.path(), "bingle_output.py", &[], 1);
    common::check_ok(&out, "bingle_output.py");
    // ESyS's standard output also has its MPI start-up lines, one per process in any order
    let esys = std::fs::read_to_string(reference("bingle_output/stdout.txt")).unwrap();
    let want: String = esys
        .lines()
        .filter(|l| !l.starts_with("CSubLatticeControler::") && !l.starts_with("slave started"))
        .map(|l| format!("{l}\n"))
        .collect();
    assert_eq!(want.lines().count(), 100, "ESyS's printed lines");
    assert_eq!(String::from_utf8_lossy(&out.stdout), want);
}

#[test]
fn bingle_chk_writes_esys_s_checkpoints() {
    let all = listings();
    let dir = stage(all.path(), "bingle_chk.py", &[]);
    let out = common::run(dir.path(), "bingle_chk.py", &[], 1);
    common::check_ok(&out, "bingle_chk.py");
    let mut n = 0;
    for e in std::fs::read_dir(reference("bingle_chk")).unwrap() {
        let f = e.unwrap().file_name().to_string_lossy().into_owned();
        let want = std::fs::read_to_string(reference("bingle_chk").join(&f)).unwrap();
        let got = std::fs::read_to_string(dir.path().join(&f))
            .unwrap_or_else(|_| panic!("esys-rs wrote no {f}"));
        if f.ends_with("_0.txt") {
            // the header: all but its version line, where esys-rs writes `_bzr_rev. 0` so that
            // Debian's dump2vtk reads the file (README)
            let lines = |t: &str| -> Vec<String> {
                t.lines()
                    .enumerate()
                    .filter(|(k, _)| *k != 4)
                    .map(|(_, l)| l.to_string())
                    .collect()
            };
            assert_eq!(lines(&got), lines(&want), "{f}");
        } else {
            assert_eq!(got, want, "{f}");
        }
        n += 1;
    }
    assert_eq!(n, 202, "checkpoint files");
}

/// The shear cell (2D, bonded walls under a servo, two helper modules): ESyS's first 2000 saver
/// rows. Its 511 discs are ESyS's (the 2D wall solver: findings/fillin9.md), so the kinetic
/// energy and the wall position are ESyS's in every row here (in the whole run: 61 170 and
/// 12 806 rows of 100 000); the walls' forces start as round-off noise (2e-5 against the normal
/// force's 400) and part in their last printed digit from row 1626, so there every number is
/// held to 1e-11 of its file's largest value (the savers' 11 printed digits).
#[test]
fn shearcell_follows_esys_for_its_first_2000_rows() {
    let all = listings();
    let dir = stage(
        all.path(),
        "shearcell.py",
        &["WallLoader.py", "ServoWallLoader.py"],
    );
    let out = common::run(dir.path(), "shearcell.py", &[], 2);
    common::check_ok(&out, "shearcell.py");
    for f in ["ekin.dat", "out_Force.dat", "out_Position.dat"] {
        let rows = |t: &str| -> Vec<Vec<f64>> {
            t.lines()
                .take(2001)
                .map(|l| l.split_whitespace().map(|w| w.parse().unwrap()).collect())
                .collect()
        };
        let want_text = std::fs::read_to_string(reference("shearcell").join(f)).unwrap();
        let got_text = std::fs::read_to_string(dir.path().join(f)).unwrap();
        if f != "out_Force.dat" {
            for (k, (a, b)) in got_text
                .lines()
                .zip(want_text.lines())
                .take(2001)
                .enumerate()
            {
                assert_eq!(a, b, "{f}: row {k}");
            }
        }
        let want = rows(&want_text);
        let got = rows(&got_text);
        assert_eq!(got.len(), want.len(), "{f}: rows");
        let columns = want[0].len();
        let scale = want.iter().flatten().map(|x| x.abs()).fold(0.0, f64::max);
        for c in 0..columns {
            for (k, (a, b)) in got.iter().zip(&want).enumerate() {
                assert_eq!(a.len(), columns, "{f}: row {k}");
                let d = (a[c] - b[c]).abs();
                assert!(
                    d <= 1e-11 * scale,
                    "{f}: row {k} column {c}: {} against ESyS's {} (scale {scale})",
                    a[c],
                    b[c]
                );
            }
        }
    }
}

/// The slope (5167 spheres from RandomBoxPacker, friction, gravity, 50 000 steps): its packing is
/// ESyS's bit for bit (tests/packers.rs), and so is the run to the checkpoints' printed digits:
/// every number of every particle at t = 21 000 equals ESyS's (the rows in id order; ESyS writes
/// its storage order), particles that left the domain through its faces having gone on
/// meeting the slope's particles as in ESyS (findings/lost_contacts/). At t = 22 000 one
/// particle parts (tutorial_rerun.md, 2026-12-25 addendum).
#[test]
fn slope_fail_is_esys_s_to_every_printed_digit_until_t_21000() {
    let all = listings();
    let dir = stage(all.path(), "slope_fail.py", &[]);
    let out = common::run(dir.path(), "slope_fail.py", &[], 1);
    common::check_ok(&out, "slope_fail.py");
    let f = "slope_data_t=21000_1.txt";
    let rows = |t: &str| -> (String, Vec<String>) {
        let mut lines = t.lines();
        let count = lines.next().unwrap_or_default().to_string();
        let mut v: Vec<String> = lines.map(String::from).collect();
        // column 5 is the particle's id
        let id = |l: &String| -> i64 {
            l.split(' ')
                .nth(4)
                .and_then(|w| w.parse().ok())
                .unwrap_or(-1)
        };
        v.sort_by_key(id);
        (count, v)
    };
    let (n_want, want) = rows(&std::fs::read_to_string(reference("slope_fail").join(f)).unwrap());
    let (n_got, got) = rows(&std::fs::read_to_string(dir.path().join(f)).unwrap());
    assert_eq!(n_got, n_want, "{f}: particle count");
    assert_eq!(got.len(), want.len(), "{f}: rows");
    for (a, b) in got.iter().zip(&want) {
        assert_eq!(a, b, "{f}");
    }
}
