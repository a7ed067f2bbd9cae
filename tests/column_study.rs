//! The column collapse at a ~ 2 (a ~1100-grain quick-study column, T1 and T2 of the paper):
//! it comes to rest, the normalised run-out of T1 (rolling resistance eta = 0.1) lies in the
//! experimental band [0.8 x Lube 2005, 1.2 x Lajeunesse 2005] of ../shared/research/anchors.md
//! §1.3, and without rolling resistance (T2) the run-out is longer (the paper's §4.3 finding).
//! The energy budget closes on both runs.

use esys_rs::analysis::laws::runout_band;
use esys_rs::analysis::study::{run_study, StudySpec};
use std::path::Path;

#[test]
fn column_at_a2_rests_in_the_experimental_band_and_eta0_runs_further() {
    let dir = tempfile::tempdir().unwrap();
    let mut spec = StudySpec::preset("quick").unwrap();
    spec.aspect_ratios = vec![2.0];
    spec.series = vec!["T1".into(), "T2".into()];
    spec.exe = Some(env!("CARGO_BIN_EXE_esys-rs").into());
    let deck =
        Path::new(env!("CARGO_MANIFEST_DIR")).join("esys_scripts/column_collapse/collapse.py");
    let sums = run_study(&spec, &deck, dir.path(), true).unwrap();
    let (t1, t2) = (&sums[0], &sums[1]);
    assert_eq!((t1.series.as_str(), t2.series.as_str()), ("T1", "T2"));
    for s in [t1, t2] {
        assert!((s.aspect_ratio - 2.0).abs() < 0.2, "a = {}", s.aspect_ratio);
        let c = s.energy_closure_max_rel_error.unwrap();
        assert!(c < 1e-6, "{}: closure {c:e}", s.series);
    }
    let t_rest = t1.t_rest.expect("T1 comes to rest");
    assert!(t_rest < t1.t_end, "{t_rest}");
    let (lo, hi) = runout_band(t1.aspect_ratio);
    assert!(
        t1.runout_normalised >= lo && t1.runout_normalised <= hi,
        "T1 run-out {} outside [{lo}, {hi}]",
        t1.runout_normalised
    );
    assert!(
        t2.runout_normalised > t1.runout_normalised,
        "T2 {} vs T1 {}",
        t2.runout_normalised,
        t1.runout_normalised
    );
}
