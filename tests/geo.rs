//! `.geo` files: write -> read round-trips exactly, on real files and on every format version.

use esys_rs::error::Source;
use esys_rs::input::geo::{parse_geo, read_geo, write_geo};
use std::path::PathBuf;

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

#[test]
fn real_files_round_trip_exactly() {
    for f in [
        "esys_scripts/reference/deposit.geo",
        "esys_scripts/column_collapse/small_settled.geo",
        "esys_scripts/column_collapse/bench_settled.geo",
    ] {
        let g = read_geo(&root().join(f)).unwrap();
        let text = write_geo(&g);
        let back = parse_geo(&Source::new("rewritten.geo", text.clone())).unwrap();
        assert_eq!(back, g, "{f}: read(write(g)) != g");
        assert_eq!(write_geo(&back), text, "{f}: writing is not stable");
    }
    let g = read_geo(&root().join("esys_scripts/column_collapse/bench_settled.geo")).unwrap();
    assert_eq!(g.particles.len(), 18336);
    assert_eq!(g.periodic, [true, false, false]);
}

#[test]
fn versions_1_1_1_2_1_3_and_bonds() {
    let body = "BeginParticles\nSimple\n2\n0 0 0 0.5 0 1\n1 0 0 0.5 7 2\nEndParticles\nBeginConnect\n1\n0 7 3\nEndConnect\n";
    let v11 =
        format!("LSMGeometry 1.1\nBoundingBox -1 -1 -1 2 1 1\nPeriodicBoundaries 0 0 0\n{body}");
    let v13 = format!("LSMGeometry 1.3\nBoundingBox -1 -1 -1 2 1 1\nPeriodicBoundaries 1 0 0\nDimension 3D\nGengeoVersion 1.2 r231\n{body}");
    for text in [v11, v13] {
        let g = parse_geo(&Source::new("v.geo", text.clone())).unwrap();
        assert_eq!(g.particles[1].id, 7);
        assert_eq!(g.bonds.len(), 1);
        assert_eq!(g.bonds[0].tag, 3);
        let back = parse_geo(&Source::new("w.geo", write_geo(&g))).unwrap();
        assert_eq!(back, g);
    }
    // line breaks carry no meaning (ESyS reads tokens with >>)
    let flat = "LSMGeometry 1.2 BoundingBox 0 0 0 1 1 1 PeriodicBoundaries 0 0 0 Dimension 3D BeginParticles Simple 1 0.5 0.5 0.5 0.1 3 1 EndParticles";
    let g = parse_geo(&Source::new("flat.geo", flat)).unwrap();
    assert_eq!(g.particles[0].radius, 0.1);
    assert!(g.bonds.is_empty());
}
