//! `GougeConfig`: lattice pads, random driving blocks and a gouge of grains packed along y into
//! one neighbour table (reference_data/esys/findings/gouge.md). `esys_scripts/reference/
//! gouge_config.py` builds four gouges, and esys-rs must print what real ESyS printed for the same
//! deck (`reference_data/esys/geometry/gouge.txt`, provenance beside it) and write the same
//! `.geo` files: to the bit in the three lattice-only cases (maxInsertFails 0: layout, pads,
//! block and gouge lattices, tags, connections, the file). With random fill the list is ESyS's
//! particle for particle, to the tangent solver's round-off (the table's geometry and the fill's
//! end were traced: reference_data/esys/findings/gouge_table.md), and over eight seeds
//! (`gouge_stats.py`, `gouge_stats.txt`) every seed prints ESyS's line and the means of the
//! counts, volumes and connections lie within three of ESyS's seed-to-seed deviations.

mod common;

use std::collections::BTreeMap;

fn cases(text: &str) -> BTreeMap<String, Vec<String>> {
    let mut out: BTreeMap<String, Vec<String>> = BTreeMap::new();
    let mut cur = String::new();
    for l in text.lines() {
        if l.starts_with("case ") {
            cur = l.split(':').next().unwrap_or(l).to_string();
        }
        out.entry(cur.clone()).or_default().push(l.to_string());
    }
    out
}

fn run(deck: &str) -> (tempfile::TempDir, String) {
    let root = common::root();
    let work = tempfile::tempdir().unwrap();
    std::fs::copy(
        root.join("esys_scripts/reference").join(deck),
        work.path().join(deck),
    )
    .unwrap();
    let out = common::run(work.path(), deck, &[], 1);
    common::check_ok(&out, deck);
    let text = String::from_utf8_lossy(&out.stdout).into_owned();
    (work, text)
}

#[test]
fn lattice_gouges_are_esys_s_to_the_bit() {
    let geometry = common::root().join("reference_data/esys/geometry");
    let (work, text) = run("gouge_config.py");
    let got = cases(&text);
    let want = cases(&std::fs::read_to_string(geometry.join("gouge.txt")).unwrap());
    for name in ["lattice", "lattice_pairs", "thin_pad"] {
        let key = format!("case {name}");
        let (g, w) = (&got[&key], &want[&key]);
        for (k, (a, b)) in g.iter().zip(w).enumerate() {
            assert_eq!(a, b, "{name}: line {k}");
        }
        assert_eq!(g.len(), w.len(), "{name}: lines");
        let file = format!("gouge_{name}.geo");
        let a = std::fs::read_to_string(work.path().join(&file)).unwrap();
        let b = std::fs::read_to_string(geometry.join(&file)).unwrap();
        assert!(a == b, "{file} differs from ESyS's");
    }
    // with random fill too: the fill's trials and tangent fits are ESyS's (gouge_table.md,
    // fillin5.md, fillin6.md), so every line and the .geo file are ESyS's to the bit
    let (g, w) = (&got["case packed"], &want["case packed"]);
    assert_eq!(g.len(), w.len(), "packed: lines");
    for (k, (a, b)) in g.iter().zip(w).enumerate() {
        assert_eq!(a, b, "packed: line {k}");
    }
    let a = std::fs::read_to_string(work.path().join("gouge_packed.geo")).unwrap();
    let b = std::fs::read_to_string(geometry.join("gouge_packed.geo")).unwrap();
    assert!(a == b, "gouge_packed.geo differs from ESyS's");
}

#[test]
fn packed_gouges_match_esys_statistics_over_seeds() {
    let (_work, text) = run("gouge_stats.py");
    let want = std::fs::read_to_string(
        common::root().join("reference_data/esys/geometry/gouge_stats.txt"),
    )
    .unwrap();
    // columns: seed S pads N blocks N gouge N vol_blocks V vol_gouge V conns N
    let stat = |t: &str, col: usize| -> Vec<f64> {
        t.lines()
            .filter(|l| l.starts_with("seed"))
            .map(|l| l.split(' ').nth(col).unwrap().parse().unwrap())
            .collect()
    };
    let mean_sd = |v: &[f64]| {
        let m = v.iter().sum::<f64>() / v.len() as f64;
        let var = v.iter().map(|x| (x - m) * (x - m)).sum::<f64>() / (v.len() - 1) as f64;
        (m, var.sqrt())
    };
    for (name, col) in [
        ("blocks", 5),
        ("gouge", 7),
        ("vol_blocks", 9),
        ("vol_gouge", 11),
        ("conns", 13),
    ] {
        let (we, se) = mean_sd(&stat(&want, col));
        let (mo, _) = mean_sd(&stat(&text, col));
        let z = (mo - we) / se;
        println!("{name:10} ESyS {we:9.3} +- {se:7.3}   esys-rs {mo:9.3}   ({z:+.1} sd)");
        assert!(
            z.abs() <= 3.0,
            "{name}: {mo} is {z:.1} of ESyS's deviations from {we}"
        );
    }
    // every seed ends with ESyS's counts, volumes and connections (seed 8 since the four-sphere
    // fit follows ESyS's arithmetic: its ill-conditioned root, findings/gouge_table.md §4)
    let lines = |t: &str| -> Vec<String> {
        t.lines()
            .filter(|l| l.starts_with("seed"))
            .map(String::from)
            .collect()
    };
    let (g, w) = (lines(&text), lines(&want));
    assert_eq!(g.len(), 8, "seeds");
    for k in 0..8 {
        assert_eq!(g[k], w[k], "seed {}", k + 1);
    }
    let pads = stat(&text, 3);
    assert!(
        pads.iter().all(|&n| n == 45.0),
        "pads are a lattice: {pads:?}"
    );
}
