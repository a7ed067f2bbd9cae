//! esys-rs against real ESyS-Particle: every reference deck of `esys_scripts/reference/` is run
//! with esys-rs and every output file is compared with the one Debian's esys-particle 2.3.5 wrote
//! (`reference_data/esys/<case>/A`, provenance beside it).
//!
//! ESyS's own spread is measured by running the same deck again: in another worker layout
//! (`.../B`) and, where the layouts agree bit for bit (ESyS's results turned out not to depend on
//! the layout), on an input with one coordinate changed in its last written digit (`.../P`). The
//! first row where any of these stops agreeing with A to the printed precision is the file's
//! "chaos floor". Rows before it must match ESyS to the printed precision. From the floor on,
//! esys-rs is one more realisation of the same chaotic trajectory (its round-off differs from
//! ESyS's where contact forces are summed in another order), so it may differ from A by at most
//! `DRIFT_FACTOR` times the largest difference between A and ESyS's own re-runs up to that row,
//! relative to the column's magnitude.

mod common;

use esys_compare::{diff_series, series_in, FileDiff, Style};

/// esys-rs's drift from A, past the chaos floor, in units of ESyS's own A-vs-B drift.
const DRIFT_FACTOR: f64 = 10.0;

fn skip(name: &str) -> bool {
    name == "COMMAND" || name.ends_with(".log") || is_checkpoint(name)
}

/// Checkpoint files, `<prefix>_t=<step>_<rank>.txt` (snapshots and restart dumps).
fn is_checkpoint(name: &str) -> bool {
    name.contains("_t=") && name.ends_with(".txt")
}

/// A checkpoint's text with ESyS's arbitrary orders taken out: the header without its version
/// line (ESyS writes no revision number there, esys-rs writes 0 so that the file loads), and in
/// a data file the particle lines sorted by id (ESyS lists them in its cell order), and a
/// restart dump's interaction lines sorted (ESyS lists them in its storage order).
fn canonical(file: &str, text: &str) -> String {
    let lines: Vec<&str> = text.lines().collect();
    if file.ends_with("_0.txt") {
        // and without the list of data files: ESyS writes one per worker
        let files_line = |l: &str| l.split_whitespace().all(|w| w.ends_with(".txt"));
        return lines
            .iter()
            .enumerate()
            .filter(|(k, l)| *k != 4 && !files_line(l))
            .map(|(_, l)| *l)
            .collect::<Vec<_>>()
            .join("\n");
    }
    // a restart dump starts with the grid's base point and first cell: 3 numbers each
    let restart = lines.len() > 2 && lines[0].split_whitespace().count() == 3;
    let head = if restart { 2 } else { 0 };
    let n: usize = lines[head].trim().parse().unwrap();
    let mut out: Vec<&str> = lines[..=head].to_vec();
    let mut body: Vec<&str> = lines[head + 1..=head + n].to_vec();
    body.sort_by_key(|l| {
        l.split_whitespace()
            .nth(4)
            .and_then(|t| t.parse::<i64>().ok())
    });
    out.extend(body);
    let mut rest = &lines[head + n + 1..];
    while !rest.is_empty() {
        // a block of interactions: type, count, lines (the lines sorted)
        if rest.len() > 1 && rest[0] == "RotFriction" {
            let m: usize = rest[1].trim().parse().unwrap_or(0);
            out.extend(&rest[..2]);
            let mut block: Vec<&str> = rest[2..2 + m].to_vec();
            block.sort();
            out.extend(block);
            rest = &rest[2 + m..];
        } else {
            out.push(rest[0]);
            rest = &rest[1..];
        }
    }
    out.join("\n")
}

/// ESyS's checkpoint file `f`, as esys-rs writes it: ESyS writes a snapshot's particles into
/// one data file per worker (`_1`, `_2`, ...) and esys-rs into `_1` alone, so `_1` is the
/// workers' lines under one count and the other data files are none (restart dumps, with their
/// per-worker grid and interactions, are compared from one-worker layouts only).
fn esys_checkpoint(dir: &std::path::Path, f: &str) -> Option<String> {
    let text = std::fs::read_to_string(dir.join(f)).unwrap();
    let (stem, rank) = f.strip_suffix(".txt")?.rsplit_once('_')?;
    let first = text.lines().next().unwrap_or("");
    let snapshot = first.trim().parse::<usize>().is_ok();
    match rank {
        "0" => Some(text),
        _ if !snapshot => Some(text),
        "1" => {
            // each worker's file: its count, its particles, then the (empty) bond and mesh
            // sections, which are kept once
            let (mut n, mut body, mut tail) = (0, Vec::new(), Vec::new());
            for k in 1.. {
                let Ok(t) = std::fs::read_to_string(dir.join(format!("{stem}_{k}.txt"))) else {
                    break;
                };
                let lines: Vec<&str> = t.lines().collect();
                let m: usize = lines[0].trim().parse().unwrap();
                n += m;
                body.extend(lines[1..=m].iter().map(|l| l.to_string()));
                if k == 1 {
                    tail.extend(lines[m + 1..].iter().map(|l| l.to_string()));
                }
            }
            Some(format!("{n}\n{}\n{}", body.join("\n"), tail.join("\n")))
        }
        _ => None,
    }
}

/// Checkpoints (`CheckPointPrms` snapshots and `RestartCheckPointPrms` dumps), compared in
/// [`canonical`] form: every number must agree to 9 digits (a snapshot's printed precision).
fn check_snapshots(
    name: &str,
    a: &std::path::Path,
    ours: &std::path::Path,
    failures: &mut Vec<String>,
) -> usize {
    let mut n = 0;
    let mut files: Vec<_> = std::fs::read_dir(a)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|f| is_checkpoint(f))
        .collect();
    files.sort();
    for f in files {
        let Some(theirs) = esys_checkpoint(a, &f) else {
            continue;
        };
        let Ok(mine) = std::fs::read_to_string(ours.join(&f)) else {
            failures.push(format!("{name}: esys-rs wrote no {f}"));
            continue;
        };
        let canon = |t: &str| canonical(&f, t);
        let d =
            esys_compare::diff_text(&canon(&theirs), &canon(&mine), Style { g_digits: 9 }, false);
        if let Some(m) = d.structure {
            failures.push(format!("{name}: {f}: shape differs from ESyS: {m}"));
        } else if let Some(k) = d.first_inexact() {
            let (c, x, y) = d.rows[k].first.clone().unwrap_or_default();
            failures.push(format!(
                "{name}: {f}: line {k} differs from ESyS in column {c}: ESyS {x}, esys-rs {y}"
            ));
        }
        n += 1;
    }
    n
}

#[allow(non_snake_case)]
fn case(name: &str) {
    let root = common::root();
    let cases = std::fs::read_to_string(root.join("esys_scripts/reference/cases.txt")).unwrap();
    let line = cases
        .lines()
        .find(|l| l.split_whitespace().next() == Some(name))
        .unwrap_or_else(|| panic!("case {name} not in cases.txt"));
    let f: Vec<&str> = line.split_whitespace().collect();
    let (deck, nw_a) = (f[1], f[2]);
    let mut args: Vec<&str> = f[4..].to_vec();
    args.push(nw_a);
    let deck_path = root.join("esys_scripts").join(deck);
    let dir = common::stage(deck_path.parent().unwrap());
    let out = common::run(
        dir.path(),
        deck_path.file_name().unwrap().to_str().unwrap(),
        &args,
        2,
    );
    common::check_ok(&out, &format!("esys-rs on {name}"));
    let refdir = root.join("reference_data/esys").join(name);
    let a = refdir.join("A");
    let reruns: Vec<_> = ["B", "P"]
        .iter()
        .map(|d| refdir.join(d))
        .filter(|d| d.is_dir())
        .collect();
    let series = series_in(&a, &skip).unwrap();
    assert!(!series.is_empty(), "no reference files for {name}");
    let mut report = Vec::new();
    let mut failures = Vec::new();
    for s in &series {
        let style = Style::default();
        let ours: FileDiff = diff_series(s, &a, dir.path(), style).unwrap();
        let spread: Vec<FileDiff> = reruns
            .iter()
            .map(|d| diff_series(s, &a, d, style).unwrap())
            .collect();
        // ESyS's own spread per row: exact only if every re-run is, drift = the largest of them
        let rows = ours.rows.len();
        let theirs = FileDiff {
            rows: (0..rows)
                .map(|k| {
                    let rs: Vec<_> = spread.iter().filter_map(|d| d.rows.get(k)).collect();
                    esys_compare::RowDiff {
                        exact: rs.iter().all(|r| r.exact),
                        rel: rs.iter().map(|r| r.rel).fold(0.0, f64::max),
                        first: None,
                    }
                })
                .collect(),
            structure: None,
        };
        if let Some(m) = &ours.structure {
            failures.push(format!("{}: shape differs from ESyS: {m}", s.name));
            continue;
        }
        let floor = theirs.first_inexact().unwrap_or(theirs.rows.len());
        let mut drift_b: f64 = 0.0;
        for (k, r) in ours.rows.iter().enumerate() {
            if k < floor {
                if !r.exact {
                    let (c, x, y) = r.first.clone().unwrap_or_default();
                    failures.push(format!("{}: row {k} (before the chaos floor at row {floor}) differs from ESyS in column {c}: ESyS {x}, esys-rs {y}", s.name));
                    break;
                }
            } else {
                drift_b = drift_b.max(theirs.rows.get(k).map(|t| t.rel).unwrap_or(0.0));
                let allowed = DRIFT_FACTOR * drift_b;
                if !r.exact && r.rel > allowed {
                    failures.push(format!(
                        "{}: row {k} (past the chaos floor at row {floor}) differs from ESyS by {:.3e} of the column scale; ESyS's own layouts differ by {:.3e} up to here (allowed {:.3e})",
                        s.name, r.rel, drift_b, allowed
                    ));
                    break;
                }
            }
        }
        report.push(format!(
            "{:<28} rows {:>4}  chaos floor {:>5}  esys-rs exact through row {:>5}  max rel diff esys-rs {:.2e}, ESyS re-runs {:.2e}",
            s.name,
            ours.rows.len(),
            if floor == theirs.rows.len() { "none".to_string() } else { floor.to_string() },
            ours.first_inexact().map(|k| k as i64 - 1).unwrap_or(ours.rows.len() as i64 - 1),
            ours.max_rel(),
            theirs.max_rel()
        ));
    }
    let snaps = check_snapshots(name, &a, dir.path(), &mut failures);
    if snaps > 0 {
        report.push(format!(
            "checkpoint files (particles by id, 9 digits): {snaps}"
        ));
    }
    println!("case {name}:\n  {}", report.join("\n  "));
    assert!(
        failures.is_empty(),
        "case {name}:\n{}\n\nreport:\n  {}",
        failures.join("\n"),
        report.join("\n  ")
    );
}

macro_rules! cases {
    ($($t:ident),*) => { $( #[test] #[allow(non_snake_case)] fn $t() { case(stringify!($t)); } )* };
}

cases!(
    two_NRotElastic,
    two_NRotElasticScaled,
    two_RotElastic,
    two_NRotFriction,
    two_NRotFrictionScaled,
    two_RotFriction,
    two_RotFrictionSawtooth,
    two_FrictionE,
    two_LinearDashpot,
    block_slide,
    gravity_deposit,
    periodic_x,
    runnable_wall,
    lost_contact,
    lost_meets,
    lost_return,
    lost_return_undamped,
    column_small,
    api_mix,
    column_small_30k,
    particle_api,
    particle_api_lin,
    wall_servo,
    block_pack,
    restart,
    mesh_floor,
    mesh_hopper,
    sphere_body,
    vw_friction,
    buoyancy,
    abc_damping,
    tagged_saver,
    trigger,
    thermal,
    thermal_elastic,
    bonded_servo,
    deck_2d,
    vi_friction,
    thermal_friction
);
