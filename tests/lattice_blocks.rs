//! In-deck lattice blocks (`SimpleBlock`, `CubicBlock`, `HexagBlock` of `esys.lsm.geometry`) give
//! real ESyS's particle lists to the last bit: every block list stored from Debian's ESyS in
//! `reference_data/esys/geometry/` (generator `esys_scripts/reference/geometry_lists.py`,
//! provenance beside the lists) is rebuilt by a deck and compared line by line, `repr` floats.

mod common;

/// The deck that rebuilds one list: the file's header line is the Python that made the block
/// (`CubicBlock([2, 2, 3], 0.7, ZYX)`, possibly `then translate(Vec3(...))`).
fn deck_for(header: &str) -> String {
    let h = header.trim_start_matches("# ");
    let (make, translate) = match h.split_once(" then ") {
        Some((m, t)) => (m, Some(t)),
        None => (h, None),
    };
    let mut make = make.to_string();
    for o in ["XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX"] {
        make = make.replace(&format!(", {o})"), &format!(", Orientation.{o})"));
    }
    let mut d =
        format!("from esys.lsm.geometry import *\nfrom esys.lsm.util import *\nb = {make}\n");
    if let Some(t) = translate {
        d.push_str(&format!("b.{t}\n"));
    }
    d.push_str(
        "bb = b.getBBox()\n\
         print('# getBBox min %r max %r' % (tuple(bb.getMinPt()), tuple(bb.getMaxPt())))\n\
         print('# n = %d' % b.getNumSpheres())\n\
         print('# columns: id tag x y z r mass')\n\
         for s in b:\n    p = s.getPosn()\n    print('%d %d %r %r %r %r %r' % (s.getId(), s.getTag(), p[0], p[1], p[2], s.getRadius(), s.getMass()))\n",
    );
    d
}

#[test]
fn blocks_match_esys_lists_bit_for_bit() {
    let dir = common::root().join("reference_data/esys/geometry");
    let mut checked = 0;
    for e in std::fs::read_dir(&dir).unwrap() {
        let path = e.unwrap().path();
        let name = path.file_name().unwrap().to_string_lossy().to_string();
        if !name.ends_with("block") && !name.contains("block_") {
            continue;
        }
        let want = std::fs::read_to_string(&path).unwrap();
        let header = want.lines().next().unwrap();
        let work = tempfile::tempdir().unwrap();
        std::fs::write(work.path().join("deck.py"), deck_for(header)).unwrap();
        let out = common::run(work.path(), "deck.py", &[], 1);
        common::check_ok(&out, &name);
        let got = String::from_utf8_lossy(&out.stdout);
        let want_body: Vec<&str> = want.lines().skip(1).collect();
        let got_lines: Vec<&str> = got.lines().collect();
        assert_eq!(
            got_lines.len(),
            want_body.len(),
            "{name}: line count ({header})"
        );
        for (k, (g, w)) in got_lines.iter().zip(&want_body).enumerate() {
            assert_eq!(g, w, "{name}: line {} differs ({header})", k + 2);
        }
        checked += 1;
    }
    assert_eq!(
        checked, 11,
        "the 11 block lists of reference_data/esys/geometry"
    );
}
