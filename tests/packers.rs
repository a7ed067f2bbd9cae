//! In-deck random packers (`RandomBoxPacker`, `RandomSpherePacker`, `CubicBoxPacker`) against
//! the lists real ESyS 2.3.5 made (reference_data/esys/geometry/, and packer_stats/ with ten seeds
//! per case; generators esys_scripts/reference/geometry_lists.py and make_packer_stats.py).
//!
//! What is exact and what is statistical (reference_data/esys/findings/packers.md §7): the seed
//! lattice and its radius draws are ESyS's (every id, tag, position, radius and mass to the bit),
//! so a lattice-only packing (maxInsertFails 0)
//! must be a prefix of ESyS's full list, and `CubicBoxPacker` equal to it. The
//! insertion phase follows ESyS's design but solves the tangent spheres with its own arithmetic,
//! so its spheres agree with ESyS's to round-off while the trial decisions stay the same (in the
//! non-periodic 3D boxes, often the whole list), and beyond that the packings agree in their
//! statistics: over the same seeds, the mean of every statistic (count, solid fraction, radius
//! quartiles, share of small radii, touching neighbours) lies within three of ESyS's own
//! seed-to-seed standard deviations of ESyS's mean, and no pair overlaps by more than the
//! packer's tolerance.

mod common;

use std::collections::BTreeMap;
use std::path::Path;

#[derive(Clone, Copy, Debug)]
struct S {
    p: [f64; 3],
    r: f64,
}

/// The spheres of a list (`id tag x y z r mass` lines), and the header's packer call and seed.
fn read_list(path: &Path) -> (String, u32, Vec<String>) {
    let text = std::fs::read_to_string(path).unwrap();
    let mut lines = text.lines();
    let ctor = lines.next().unwrap().trim_start_matches("# ").to_string();
    let seed_line = lines.next().unwrap();
    let seed = seed_line
        .split("seedDefaultRng(")
        .nth(1)
        .and_then(|s| s.split(')').next())
        .and_then(|s| s.parse().ok())
        .unwrap_or(5489);
    let rows = text
        .lines()
        .filter(|l| !l.starts_with('#') && !l.trim().is_empty())
        .map(str::to_string)
        .collect();
    (ctor, seed, rows)
}

fn spheres(rows: &[String]) -> Vec<S> {
    rows.iter()
        .map(|l| {
            let v: Vec<f64> = l.split_whitespace().map(|x| x.parse().unwrap()).collect();
            S {
                p: [v[2], v[3], v[4]],
                r: v[5],
            }
        })
        .collect()
}

/// The packer call of a header in the deck language (the headers use Python's spelling, with
/// `[T,F,F]` shorthands and `BoundingBox((..),(..))` in the older files).
fn ctor_of(header: &str) -> String {
    let c = header.split("  [").next().unwrap();
    let mut c = c
        .replace("[T,F,F]", "[True,False,False]")
        .replace("[F,F,F]", "[False,False,False]")
        .replace("BoundingSphere((", "BoundingSphere(Vec3(");
    if let Some(i) = c.find("BoundingBox((") {
        let rest = &c[i + "BoundingBox(".len()..];
        let end = rest.find("))").unwrap() + 2;
        let inner = &rest[..end];
        let fixed = inner.replacen('(', "Vec3(", 2);
        c = format!("{}BoundingBox({}{}", &c[..i], fixed, &rest[end..]);
    }
    c
}

/// Run one deck making `(ctor, seed)` packings; each list comes back as `id tag x y z r mass`
/// lines formatted like the references.
fn pack_all(jobs: &[(String, u32)]) -> Vec<Vec<String>> {
    let mut deck = String::from("from esys.lsm.geometry import *\nfrom esys.lsm.util import *\n");
    for (ctor, seed) in jobs {
        deck.push_str(&format!(
            "seedDefaultRng({seed})\np = {ctor}\np.generate()\nprint('=== %d' % p.getNumSpheres())\n\
             for s in p.getSimpleSphereCollection():\n    q = s.getPosn()\n    \
             print('%d %d %r %r %r %r %r' % (s.getId(), s.getTag(), q[0], q[1], q[2], s.getRadius(), s.getMass()))\n"
        ));
    }
    let work = tempfile::tempdir().unwrap();
    std::fs::write(work.path().join("deck.py"), deck).unwrap();
    let out = common::run(work.path(), "deck.py", &[], 1);
    common::check_ok(&out, "packer deck");
    let text = String::from_utf8_lossy(&out.stdout).to_string();
    let mut lists: Vec<Vec<String>> = Vec::new();
    for l in text.lines() {
        if l.starts_with("=== ") {
            lists.push(Vec::new());
        } else if let Some(cur) = lists.last_mut() {
            cur.push(l.to_string());
        }
    }
    assert_eq!(lists.len(), jobs.len());
    lists
}

fn geometry() -> std::path::PathBuf {
    common::root().join("reference_data/esys/geometry")
}

/// Every reference list of `dir` whose name starts with `prefix`.
fn lists(dir: &Path, prefix: &str) -> Vec<std::path::PathBuf> {
    let mut v: Vec<_> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| {
            let n = p.file_name().unwrap().to_string_lossy();
            n.starts_with(prefix) && n.ends_with(".txt")
        })
        .collect();
    v.sort();
    v
}

#[test]
fn the_seed_lattice_is_esys_bit_for_bit() {
    let mut files = lists(&geometry(), "randomboxpacker_");
    files.extend(lists(&geometry().join("packer_stats"), ""));
    let mut jobs = Vec::new();
    let mut want = Vec::new();
    for f in &files {
        let (ctor, seed, rows) = read_list(f);
        let ctor = ctor_of(&ctor);
        // the same packer with no insertion trials: the lattice alone
        let lattice = if ctor.starts_with("CubicBoxPacker") {
            ctor.clone()
        } else {
            let (head, tail) = ctor.split_once("maxInsertFails=").map_or_else(
                || {
                    // positional: the fourth argument
                    let parts: Vec<&str> = ctor.splitn(5, ',').collect();
                    (
                        format!("{},{},{}, 0,", parts[0], parts[1], parts[2]),
                        parts[4].to_string(),
                    )
                },
                |(h, t)| {
                    (
                        format!("{h}maxInsertFails=0,"),
                        t.split_once(',').unwrap().1.to_string(),
                    )
                },
            );
            format!("{head}{tail}")
        };
        jobs.push((lattice, seed));
        want.push((f.clone(), rows));
    }
    let got = pack_all(&jobs);
    let mut sites = 0;
    for ((f, rows), g) in want.iter().zip(&got) {
        let name = f.file_name().unwrap().to_string_lossy();
        assert!(
            !g.is_empty() && g.len() <= rows.len(),
            "{name}: {} lattice spheres, ESyS has {}",
            g.len(),
            rows.len()
        );
        for (k, (a, b)) in g.iter().zip(rows).enumerate() {
            // every field to the bit (packers.md §9: the lattice's arithmetic)
            assert!(a == b, "{name}: lattice sphere {k}: {a} vs ESyS {b}");
            sites += 1;
        }
        if name.starts_with("cubic") || name.contains("lattice_only") {
            assert_eq!(g.len(), rows.len(), "{name}: the whole list is the lattice");
        }
    }
    println!(
        "{} lists, {sites} lattice spheres: equal to ESyS's bit for bit",
        files.len()
    );
}

#[test]
fn insertions_track_esys_sphere_for_sphere() {
    // every stored list of ESyS's random packers: boxes plain, periodic in x, flat (2D), offset
    // and sparse (the tutorial's slope), and the bounding sphere. The trial decisions are ESyS's
    // (the fitters' pre-checks and neighbour queries: findings/packer_fitters.md,
    // packer_fitters2.md) and so are the tangent solvers' operations (findings/fillin3.md,
    // fillin5.md, fillin6.md): every 3D list is ESyS's bit for bit. The disc on a wall line
    // (2D) is ESyS's on every exactly representable probe but not on every generic one
    // (fillin9.md): 880 of the 881 discs are ESyS's to the bit, the last 1.1e-16 apart.
    let mut files: Vec<_> = lists(&geometry(), "random")
        .into_iter()
        .filter(|f| !f.to_string_lossy().contains("lattice_only"))
        .collect();
    let stats = geometry().join("packer_stats");
    for set in ["box4", "fine3", "circx", "flat2d", "sphere"] {
        files.extend(lists(&stats, &format!("{set}_seed")));
    }
    assert_eq!(files.len(), 7 + 10 + 6 + 10 + 10 + 10, "reference lists");
    let mut jobs = Vec::new();
    let mut want = Vec::new();
    for f in &files {
        let (ctor, seed, rows) = read_list(f);
        jobs.push((ctor_of(&ctor), seed));
        want.push(spheres(&rows));
    }
    let got = pack_all(&jobs);
    for ((f, w), g) in files.iter().zip(&want).zip(&got) {
        let g = spheres(g);
        let name = f.file_name().unwrap().to_string_lossy();
        assert_eq!(g.len(), w.len(), "{name}: sphere count");
        let worst = g
            .iter()
            .zip(w)
            .map(|(a, b)| {
                (0..3)
                    .map(|k| (a.p[k] - b.p[k]).abs())
                    .fold((a.r - b.r).abs(), f64::max)
            })
            .fold(0.0, f64::max);
        assert!(
            worst <= 1e-15,
            "{name}: a sphere differs from ESyS's by {worst:e}"
        );
        let same = g
            .iter()
            .zip(w)
            .filter(|(a, b)| a.p == b.p && a.r == b.r)
            .count();
        println!(
            "{name}: {} spheres, largest difference from ESyS {worst:.1e}, {same} bit-identical",
            g.len()
        );
        let two_d = name.contains("2d");
        assert!(
            two_d || same == g.len(),
            "{name}: {} of {} spheres are ESyS's to the bit",
            same,
            g.len()
        );
    }
}

/// A packing's statistics (the definitions of esys_scripts/reference/packer_stats.py).
fn stats(
    s: &[S],
    min_r: f64,
    max_r: f64,
    volume: f64,
    two_d: bool,
    period_x: Option<f64>,
) -> BTreeMap<&'static str, f64> {
    let n = s.len() as f64;
    let vol: f64 = s
        .iter()
        .map(|x| {
            if two_d {
                std::f64::consts::PI * x.r * x.r
            } else {
                4.0 / 3.0 * std::f64::consts::PI * x.r.powi(3)
            }
        })
        .sum();
    let mut r: Vec<f64> = s.iter().map(|x| x.r).collect();
    r.sort_by(f64::total_cmp);
    let q = |f: f64| {
        let h = (r.len() - 1) as f64 * f;
        let (i, t) = (h.floor() as usize, h - h.floor());
        if i + 1 < r.len() {
            r[i] + t * (r[i + 1] - r[i])
        } else {
            r[i]
        }
    };
    let small = r
        .iter()
        .filter(|&&x| x < min_r + 0.1 * (max_r - min_r))
        .count() as f64;
    let mut touching = 0usize;
    let mut overlap = f64::NEG_INFINITY;
    for i in 0..s.len() {
        for j in i + 1..s.len() {
            let mut d: [f64; 3] = std::array::from_fn(|k| s[i].p[k] - s[j].p[k]);
            if let Some(l) = period_x {
                d[0] -= l * (d[0] / l).round();
            }
            let gap = (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt() - s[i].r - s[j].r;
            if gap < 1e-9 * max_r {
                touching += 1;
            }
            overlap = overlap.max(-gap);
        }
    }
    BTreeMap::from([
        ("N", n),
        ("phi", vol / volume),
        ("mean_r", r.iter().sum::<f64>() / n),
        ("r_q1", q(0.25)),
        ("r_q2", q(0.5)),
        ("r_q3", q(0.75)),
        ("f_small", small / n),
        ("z_touch", 2.0 * touching as f64 / n),
        ("max_ovl", overlap),
    ])
}

fn mean_sd(v: &[f64]) -> (f64, f64) {
    let m = v.iter().sum::<f64>() / v.len() as f64;
    let var = v.iter().map(|x| (x - m).powi(2)).sum::<f64>() / (v.len() - 1) as f64;
    (m, var.sqrt())
}

#[test]
fn packings_match_esys_statistics_over_seeds() {
    use std::f64::consts::PI;
    // set: (minR, maxR, tolerance, region volume, 2D, periodic x period)
    type Set = (&'static str, f64, f64, f64, f64, bool, Option<f64>);
    let sets: [Set; 5] = [
        ("box4", 0.2, 0.5, 1e-3, 64.0, false, None),
        ("fine3", 0.1, 0.3, 1e-6, 27.0, false, None),
        ("circx", 0.5, 1.0, 1e-6, 150.0, false, Some(6.0)),
        ("flat2d", 0.2, 0.5, 1e-3, 36.0, true, None),
        (
            "sphere",
            0.2,
            0.5,
            1e-3,
            4.0 / 3.0 * PI * 2.5f64.powi(3),
            false,
            None,
        ),
    ];
    let dir = geometry().join("packer_stats");
    for (set, min_r, max_r, tol, volume, two_d, period) in sets {
        let files = lists(&dir, &format!("{set}_seed"));
        assert!(files.len() >= 6, "{set}: reference lists");
        let mut jobs = Vec::new();
        let mut esys = Vec::new();
        for f in &files {
            let (ctor, seed, rows) = read_list(f);
            jobs.push((ctor_of(&ctor), seed));
            esys.push(stats(&spheres(&rows), min_r, max_r, volume, two_d, period));
        }
        let ours: Vec<_> = pack_all(&jobs)
            .iter()
            .map(|g| stats(&spheres(g), min_r, max_r, volume, two_d, period))
            .collect();
        for key in [
            "N", "phi", "mean_r", "r_q1", "r_q2", "r_q3", "f_small", "z_touch",
        ] {
            let (me, se) = mean_sd(&esys.iter().map(|s| s[key]).collect::<Vec<_>>());
            let (mo, _) = mean_sd(&ours.iter().map(|s| s[key]).collect::<Vec<_>>());
            let z = (mo - me).abs() / se;
            println!(
                "{set:7} {key:8} ESyS {me:10.4} +- {se:8.4}   esys-rs {mo:10.4}   ({z:.1} sd)"
            );
            assert!(z <= 3.0, "{set}: mean {key} {mo} is {z:.1} of ESyS's seed-to-seed deviations from ESyS's {me}");
        }
        let worst = ours
            .iter()
            .map(|s| s["max_ovl"])
            .fold(f64::NEG_INFINITY, f64::max);
        assert!(
            worst <= tol + 1e-12,
            "{set}: spheres overlap by {worst:e}, more than the tolerance {tol}"
        );
    }
}
