//! `GrainRandomBoxPacker` with grain generators written in the deck (`RndGrainGen`
//! subclasses): `esys_scripts/reference/grain_packing.py` packs four cases, and esys-rs must
//! give what real ESyS gave for the same deck (`reference_data/esys/geometry/grains.txt`,
//! provenance beside it). The grain packer is the random box packer (tests/packers.rs): its seed
//! lattice is ESyS's to the bit, and its trials fit against the grains' particles with
//! esys-rs's own tangent-sphere arithmetic, so a whole list is ESyS's to round-off while the
//! trial decisions agree (the one-particle and the gappy grains), and otherwise the lattice is
//! exact and the count within ESyS's own seed-to-seed spread (7 % for the 4x4x4 box,
//! packer_stats; the 3x3x3 box over 20 seeds below).

mod common;

use std::collections::BTreeMap;

/// The deck's output: per case header, its counts line, and its grain rows (split).
fn cases(text: &str) -> Cases {
    let mut out = Cases::new();
    let mut cur = String::new();
    for l in text.lines() {
        if l.starts_with("case ") {
            cur = l.to_string();
            out.insert(cur.clone(), (String::new(), Vec::new()));
        } else if l.starts_with("grains ") {
            out.get_mut(&cur).unwrap().0 = l.to_string();
        } else {
            let row = l.split(' ').map(String::from).collect();
            out.get_mut(&cur).unwrap().1.push(row);
        }
    }
    out
}

/// How far two grain rows differ: ids and tags (or an empty grain's id) must be equal, then
/// the largest difference of position, radius and mass.
fn diff(a: &[String], b: &[String]) -> f64 {
    if a.len() != b.len() || a.len() < 3 {
        return if a == b { 0.0 } else { f64::INFINITY };
    }
    if a[..3] != b[..3] {
        return f64::INFINITY;
    }
    a[3..]
        .iter()
        .zip(&b[3..])
        .map(|(x, y)| (x.parse::<f64>().unwrap() - y.parse::<f64>().unwrap()).abs())
        .fold(0.0, f64::max)
}

fn counts(line: &str) -> Vec<f64> {
    line.split(' ').filter_map(|t| t.parse().ok()).collect()
}

type Cases = BTreeMap<String, (String, Vec<Vec<String>>)>;

/// Run `grain_packing.py args` in esys-rs: its cases, and ESyS's from `reference` (in
/// reference_data/esys/geometry).
fn run_against(args: &[&str], reference: &str) -> (Cases, Cases) {
    let root = common::root();
    let work = tempfile::tempdir().unwrap();
    std::fs::copy(
        root.join("esys_scripts/reference/grain_packing.py"),
        work.path().join("deck.py"),
    )
    .unwrap();
    let out = common::run(work.path(), "deck.py", args, 1);
    common::check_ok(&out, &format!("grain_packing.py {}", args.join(" ")));
    let path = root.join("reference_data/esys/geometry").join(reference);
    let want = cases(&std::fs::read_to_string(path).unwrap());
    (cases(&String::from_utf8_lossy(&out.stdout)), want)
}

#[test]
fn grain_packings_are_esys_s() {
    let (got, want) = run_against(&[], "grains.txt");
    assert_eq!(got.len(), 4, "cases: {:?}", got.keys());
    for (name, (n_want, rows_want)) in &want {
        let (n_got, rows_got) = got.get(name).unwrap_or_else(|| panic!("no {name}"));
        // the seed lattice of the 3x3x3 box has 16 sites (cubicboxpacker_r0.5_box3.txt), of the
        // 4x4x4 box more; its grains are ESyS's to the bit
        let lattice = 16;
        for (k, (a, b)) in rows_got.iter().zip(rows_want).take(lattice).enumerate() {
            assert_eq!(a, b, "{name}: lattice row {k}");
        }
        let whole = name.contains("single") || name.contains("gaps");
        if whole {
            assert_eq!(n_got, n_want, "{name}");
            for (k, (a, b)) in rows_got.iter().zip(rows_want).enumerate() {
                let d = diff(a, b);
                assert!(d < 1e-6, "{name}: row {k} {a:?} vs ESyS {b:?} ({d:e})");
            }
        } else {
            let (g, w) = (counts(n_got), counts(n_want));
            println!("{name}: {n_got} against ESyS's {n_want}");
            assert_eq!(g[1], 2.0 * g[0], "{name}: two particles a grain");
            // the 3x3x3 box with 50 failures allowed is one of the seeds below, whose count
            // spreads 9 % over seeds in ESyS itself; the 4x4x4 box with 1000 spreads 7 %
            if name.contains("seed 1:") {
                let rel = (g[0] - w[0]).abs() / w[0];
                assert!(rel < 0.07, "{name}: {n_got} against ESyS's {n_want}");
            }
        }
    }
}

/// Two-particle grains over seeds 1-20 (`grain_packing.py seeds`, ESyS's output in
/// `grains_seeds.txt`). A list parts from ESyS's at the first fit whose outcome ESyS's rounding
/// decides: a radius within 1e-15 of maxRadius (ESyS's r = 0.5 -+ 1e-15 where the exact one is
/// 0.5) or two centres that ESyS makes differ in the 16th digit and esys-rs makes equal, which
/// switches the four-sphere solver's exact-zero failure (reference_data/esys/findings/
/// grain_fits.md). So: every seed lattice is ESyS's, 9 of the 20 lists are ESyS's whole at this
/// writing (0 before the singular plane fits were traced), and the mean count is ESyS's within
/// two standard errors of ESyS's own seed-to-seed spread.
#[test]
fn two_particle_grains_over_seeds() {
    let (got, want) = run_against(&["seeds"], "grains_seeds.txt");
    assert_eq!(got.len(), 20, "cases: {:?}", got.keys());
    let (mut whole, mut n_got, mut n_want) = (0, Vec::new(), Vec::new());
    for (name, (c_want, rows_want)) in &want {
        let (c_got, rows_got) = got.get(name).unwrap_or_else(|| panic!("no {name}"));
        // 16 lattice grains of two particles each
        for (k, (a, b)) in rows_got.iter().zip(rows_want).take(32).enumerate() {
            assert_eq!(a, b, "{name}: lattice row {k}");
        }
        let same = rows_got.len() == rows_want.len()
            && rows_got
                .iter()
                .zip(rows_want)
                .all(|(a, b)| diff(a, b) < 1e-6);
        whole += usize::from(same);
        n_got.push(counts(c_got)[0]);
        n_want.push(counts(c_want)[0]);
    }
    let mean = |v: &[f64]| v.iter().sum::<f64>() / v.len() as f64;
    let (m_got, m_want) = (mean(&n_got), mean(&n_want));
    let var = n_want.iter().map(|x| (x - m_want).powi(2)).sum::<f64>() / 19.0;
    // the standard error of a difference of two 20-seed means with ESyS's spread
    let se = (2.0 * var / 20.0).sqrt();
    println!("whole lists {whole} of 20; mean grains {m_got} against ESyS's {m_want} (se {se:.1})");
    assert!(whole >= 9, "{whole} of 20 lists are ESyS's whole");
    assert!(
        (m_got - m_want).abs() < 2.0 * se,
        "mean {m_got} against {m_want}, se {se}"
    );
}
