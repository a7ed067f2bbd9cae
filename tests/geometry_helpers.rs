//! The helper classes of `esys.lsm` and `esys.lsm.geometry` (id pairs, sets and vectors, tagged
//! connections, connection finders, sphere neighbours, particle collections and grains, solid
//! and hollow boxes, bounding spheres, orientations): `esys_scripts/reference/geometry_helpers.py`
//! prints what they do, and esys-rs must print what ESyS's own module printed for the same deck
//! (`reference_data/esys/geometry/helpers_output.txt`, provenance beside it), line for line.

mod common;

#[test]
fn helper_classes_print_what_esys_printed() {
    let root = common::root();
    let work = tempfile::tempdir().unwrap();
    std::fs::copy(
        root.join("esys_scripts/reference/geometry_helpers.py"),
        work.path().join("deck.py"),
    )
    .unwrap();
    let out = common::run(work.path(), "deck.py", &[], 1);
    common::check_ok(&out, "geometry_helpers.py");
    let want =
        std::fs::read_to_string(root.join("reference_data/esys/geometry/helpers_output.txt"))
            .unwrap();
    let got = String::from_utf8_lossy(&out.stdout);
    let (w, g): (Vec<&str>, Vec<&str>) = (want.lines().collect(), got.lines().collect());
    for (k, (a, b)) in g.iter().zip(&w).enumerate() {
        assert_eq!(a, b, "line {}", k + 1);
    }
    assert_eq!(g.len(), w.len(), "line count");
}
