//! The energy budget closes (`E0 = Ep + Ek + E_el + D - E_num - W_walls + E_removed` to round-off
//! at every step) on a column that settles behind a gate with global and contact damping, loses
//! the gate, and collapses with rolling resistance; and the rolling law with beta = eta = 0 is
//! RotFriction bit for bit on the shared column.

use std::path::Path;
use std::process::Command;

fn esys_rs() -> Command {
    Command::new(env!("CARGO_BIN_EXE_esys-rs"))
}

/// Run `esys-rs run --quiet DECK ARGS` in `dir`; the run must succeed.
fn run_deck(dir: &Path, deck: &Path, args: &[String]) {
    let out = esys_rs()
        .current_dir(dir)
        .args(["run", "--quiet"])
        .arg(deck)
        .args(args)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
}

fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

fn column_geo(dir: &Path, a: f64) -> (f64, f64, f64) {
    let area = 4.0e-4;
    let (li, hi) = ((area / a).sqrt(), (area * a).sqrt());
    let floor_length = li * (1.0 + 2.0 * esys_rs::analysis::laws::lajeunesse_runout(a)) + 0.01;
    let spec =
        esys_rs::input::pack::ColumnSpec::new(li, hi, 5.0e-3, floor_length, 0.5e-3, 1.0e-3, 7);
    let (g, _) = esys_rs::input::pack::column(&spec).unwrap();
    std::fs::write(dir.join("column.geo"), esys_rs::input::geo::write_geo(&g)).unwrap();
    (li, hi, floor_length)
}

#[test]
fn budget_closes_through_settling_gate_removal_and_collapse() {
    let dir = tempfile::tempdir().unwrap();
    let (li, hi, floor) = column_geo(dir.path(), 2.0);
    let deck = root().join("esys_scripts/column_collapse/collapse.py");
    run_deck(
        dir.path(),
        &deck,
        &[
            "geo=column.geo".to_string(),
            "W=0.005".into(),
            format!("Li={li}"),
            format!("Hi={hi}"),
            format!("floorLength={floor}"),
            "rMean=0.75e-3".into(),
            "settleT=0.6".into(),
            "runT=1.0".into(),
            "alpha=0.3".into(),
            "sampleT=0.01".into(),
        ],
    );
    let text = std::fs::read_to_string(dir.path().join("energy.csv")).unwrap();
    let mut lines = text.lines();
    let head: Vec<&str> = lines.next().unwrap().split(',').collect();
    let col = |n: &str| head.iter().position(|h| *h == n).unwrap();
    let (ci, di, gi, ni, wi) = (
        col("closure_rel"),
        col("D_contact_damping"),
        col("D_global_damping"),
        col("E_numerical"),
        col("W_walls"),
    );
    let rows: Vec<Vec<f64>> = lines
        .map(|l| l.split(',').map(|x| x.parse().unwrap()).collect())
        .collect();
    assert!(rows.len() > 100, "{} rows", rows.len());
    let worst = rows.iter().map(|r| r[ci].abs()).fold(0.0, f64::max);
    assert!(worst < 1e-6, "closure error {worst:e} of E0");
    let last = rows.last().unwrap();
    // the damping mechanisms took part: global damping while settling, contact damping after
    assert!(last[gi] > 0.0 && last[di] > 0.0, "{last:?}");
    // no wall moved, so walls did no work but what a removal takes (the gate's springs)
    assert!(last[wi] <= 0.0, "{last:?}");
    // and the numerical error stays small next to what was dissipated
    let dsum: f64 = [
        "D_slip",
        "D_rolling",
        "D_contact_damping",
        "D_global_damping",
    ]
    .iter()
    .map(|n| last[col(n)])
    .sum();
    assert!(
        last[ni].abs() < 0.05 * dsum,
        "E_num {} vs D {dsum}",
        last[ni]
    );
}

#[test]
fn zero_rolling_resistance_is_rot_friction_bit_for_bit() {
    let mut files = Vec::new();
    for law in ["rot", "rolling"] {
        let dir = tempfile::tempdir().unwrap();
        std::fs::copy(
            root().join("esys_scripts/column_collapse/small_settled.geo"),
            dir.path().join("small_settled.geo"),
        )
        .unwrap();
        run_deck(
            dir.path(),
            &root().join("tests/decks/rolling_vs_rotfriction.py"),
            &[law.to_string()],
        );
        let mut names: Vec<_> = std::fs::read_dir(dir.path())
            .unwrap()
            .map(|e| e.unwrap().file_name().into_string().unwrap())
            .filter(|n| n.starts_with("snap"))
            .collect();
        names.sort();
        assert!(!names.is_empty());
        let body: Vec<(String, Vec<u8>)> = names
            .iter()
            .map(|n| (n.clone(), std::fs::read(dir.path().join(n)).unwrap()))
            .collect();
        files.push(body);
    }
    assert_eq!(files[0].len(), files[1].len());
    for ((n, a), (_, b)) in files[0].iter().zip(&files[1]) {
        // the checkpoint names the interaction group's Prms class; everything else must match
        let strip =
            |v: &[u8]| String::from_utf8_lossy(v).replace("RollingFrictionPrms", "RotFrictionPrms");
        assert!(strip(a) == strip(b), "{n} differs");
    }
}
