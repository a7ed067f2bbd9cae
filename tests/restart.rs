//! `loadCheckPoint`: a run restarted from a Precision=17 restart checkpoint continues to the
//! numbers of the uninterrupted run, from a checkpoint written by real ESyS or by esys-rs.
//!
//! Reference: `reference_data/esys/restart/` (deck `esys_scripts/reference/restart.py`, made by
//! `make_restart_reference.sh`, provenance beside it): A is ESyS's uninterrupted run (its
//! checkpoint at step 3000 is the input), B the same in another worker layout (the chaos floor).
//! A resumed run's savers start afresh at step 3000: its row k is row 30 + k of A (every-100
//! series), row 6 + k of the every-500 series, and its file `.k` is A's `.k+3` (every 1000).

mod common;

use std::path::Path;

/// (file, rows of the full run before step 3000) for the every-100 / every-500 series.
const SERIES: &[(&str, usize)] = &[
    ("ekin.dat", 30),
    ("epot.dat", 30),
    ("count.dat", 30),
    ("pos_sum.dat", 30),
    ("angvel_max.dat", 30),
    ("wall_force.dat", 30),
    ("wall_pos.dat", 30),
    ("vabs_series.dat", 6),
];

fn lines(p: &Path) -> Vec<String> {
    std::fs::read_to_string(p)
        .unwrap_or_else(|e| panic!("{}: {e}", p.display()))
        .lines()
        .map(String::from)
        .collect()
}

/// Resume in a fresh folder from the checkpoint files in `from` (prefix rs17, step 3000).
fn resume(from: &Path) -> tempfile::TempDir {
    let deck = common::root().join("esys_scripts/reference/restart.py");
    let dir = tempfile::tempdir().unwrap();
    std::fs::copy(&deck, dir.path().join("restart.py")).unwrap();
    for f in ["rs17_t=3000_0.txt", "rs17_t=3000_1.txt"] {
        std::fs::copy(from.join(f), dir.path().join(f)).unwrap();
    }
    let out = common::run(dir.path(), "restart.py", &["resume", "1"], 2);
    common::check_ok(&out, "esys-rs restart.py resume 1");
    dir
}

/// The resumed run's rows and files against the full run's (rows after the loaded step: the
/// row at the loaded step itself has no interaction forces yet, in ESyS too). Returns, per
/// compared item, the first resumed row that differs (None: all equal).
fn compare(resumed: &Path, full: &Path) -> Vec<(String, Option<usize>)> {
    let mut out = Vec::new();
    for &(f, skip) in SERIES {
        let (r, a) = (lines(&resumed.join(f)), lines(&full.join(f)));
        assert_eq!(r.len() + skip, a.len(), "{f}: rows");
        let first = (1..r.len()).find(|&k| r[k] != a[skip + k]);
        out.push((f.to_string(), first));
    }
    for (stem, from) in [("pos", 0), ("f_fric", 1)] {
        for k in from..4 {
            let name = format!("{stem}.{k}.dat");
            let mut r = lines(&resumed.join(&name));
            let mut a = lines(&full.join(format!("{stem}.{}.dat", k + 3)));
            // one line per particle or interaction, in storage order: compare as sets
            r.sort();
            a.sort();
            out.push((name, (r != a).then_some(k)));
        }
    }
    out
}

/// The first row (of the rows after step 3000) where ESyS's two layouts differ in any series.
fn esys_chaos_floor(a: &Path, b: &Path) -> usize {
    SERIES
        .iter()
        .filter_map(|&(f, skip)| {
            let (x, y) = (lines(&a.join(f)), lines(&b.join(f)));
            (skip + 1..x.len())
                .find(|&k| x[k] != y[k])
                .map(|k| k - skip)
        })
        .min()
        .unwrap_or(usize::MAX)
}

#[test]
fn resumed_from_esys_checkpoint_continues_esys_uninterrupted_run() {
    let refdir = common::root().join("reference_data/esys/restart");
    let (a, b) = (refdir.join("A"), refdir.join("B"));
    let dir = resume(&a);
    let floor = esys_chaos_floor(&a, &b);
    let report = compare(dir.path(), &a);
    println!("resumed from ESyS's checkpoint vs ESyS's uninterrupted run (ESyS's layouts part at resumed row {floor}):");
    for (f, first) in &report {
        println!(
            "  {f:<16} {}",
            first.map_or("equal in every row".to_string(), |k| format!(
                "first differs at resumed row {k}"
            ))
        );
        if let Some(k) = first {
            assert!(*k >= floor, "{f}: resumed row {k} differs from ESyS's uninterrupted run before ESyS's own chaos floor (row {floor})");
        }
    }
}

#[test]
fn resumed_from_own_checkpoint_is_bit_identical_to_own_uninterrupted_run() {
    let deck = common::root().join("esys_scripts/reference/restart.py");
    let full = tempfile::tempdir().unwrap();
    std::fs::copy(&deck, full.path().join("restart.py")).unwrap();
    let out = common::run(full.path(), "restart.py", &["full", "1"], 2);
    common::check_ok(&out, "esys-rs restart.py full 1");
    let dir = resume(full.path());
    let report = compare(dir.path(), full.path());
    for (f, first) in &report {
        assert!(
            first.is_none(),
            "{f}: the resumed run differs from the uninterrupted one at resumed row {first:?}"
        );
    }
    // and the final 17-digit states are the same text
    let end = lines(&dir.path().join("end17_t=6000_1.txt"));
    let full_end = lines(&full.path().join("rs17_t=6000_1.txt"));
    assert_eq!(end, full_end, "the state at step 6000 (Precision 17)");
}
