//! `GrainRandomBoxPacker` with grain generators written in the deck (`RndGrainGen`
//! subclasses): `esys_scripts/reference/grain_packing.py` packs four cases, and esys-rs must
//! give what real ESyS gave for the same deck (`reference_data/esys/geometry/grains.txt`,
//! provenance beside it). The grain packer is the random box packer (tests/packers.rs) with the
//! trials fitting against the grains' particles; its seed lattice, its trial decisions and its
//! tangent-sphere arithmetic are ESyS's, so every list is ESyS's row for row at 17 digits.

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
        println!("{name}: {n_got} against ESyS's {n_want}");
        assert_eq!(n_got, n_want, "{name}");
        assert_eq!(rows_got.len(), rows_want.len(), "{name}: rows");
        for (k, (a, b)) in rows_got.iter().zip(rows_want).enumerate() {
            assert_eq!(a, b, "{name}: row {k}");
        }
    }
}

/// Two-particle grains over seeds 1-20 (`grain_packing.py seeds`, ESyS's output in
/// `grains_seeds.txt`): two halves of a sphere side by side make singular and nearly singular
/// fits, where ESyS's rounding decides whether a radius is a hair above maxRadius or two centres
/// are equal (reference_data/esys/findings/grain_fits.md); with ESyS's tangent arithmetic
/// (fillin5.md, fillin6.md) every list is ESyS's, row for row at 17 digits.
#[test]
fn two_particle_grains_over_seeds() {
    let (got, want) = run_against(&["seeds"], "grains_seeds.txt");
    assert_eq!(got.len(), 20, "cases: {:?}", got.keys());
    for (name, (c_want, rows_want)) in &want {
        let (c_got, rows_got) = got.get(name).unwrap_or_else(|| panic!("no {name}"));
        assert_eq!(c_got, c_want, "{name}: counts");
        assert_eq!(rows_got.len(), rows_want.len(), "{name}: rows");
        for (k, (a, b)) in rows_got.iter().zip(rows_want).enumerate() {
            assert_eq!(a, b, "{name}: row {k}");
        }
    }
}
