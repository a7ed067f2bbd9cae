//! esys-compare: compares ESyS-style text outputs (field savers, checkpoints, monitor files)
//! number by number, at the precision they were printed with.
//!
//! Two numbers agree "to the printed precision" when they differ by at most one unit in the last
//! printed digit (two true values a hair apart can round to neighbouring last digits), or by at
//! most [`NOISE_FLOOR`] of their column's magnitude: values that are sums of cancelling terms
//! (the x-velocity of a symmetric pair, 1e-15 where the column is O(1)) are pure round-off and
//! differ between any two summation orders, including ESyS's own worker layouts.
//! Per row it also reports the largest difference relative to the column magnitude, so a test can
//! bound how far two chaotic trajectories have drifted apart after they stop agreeing exactly.

use std::path::Path;

/// Differences below this fraction of a column's largest magnitude are summation-order noise.
pub const NOISE_FLOOR: f64 = 1e-9;

#[derive(Debug, Clone)]
pub struct RowDiff {
    /// Every number of the row agrees to the printed precision.
    pub exact: bool,
    /// max over columns of |a - b| / column magnitude.
    pub rel: f64,
    /// The first disagreeing number, for messages: (column, a, b).
    pub first: Option<(usize, String, String)>,
}

#[derive(Debug, Clone)]
pub struct FileDiff {
    pub rows: Vec<RowDiff>,
    /// Set when the files differ in shape (line count, token count, a non-numeric token).
    pub structure: Option<String>,
}

impl FileDiff {
    /// Index of the first row that does not agree to the printed precision.
    pub fn first_inexact(&self) -> Option<usize> {
        self.rows.iter().position(|r| !r.exact)
    }
    pub fn max_rel(&self) -> f64 {
        self.rows.iter().map(|r| r.rel).fold(0.0, f64::max)
    }
}

/// How a text file's numbers were printed: `%g` with this many significant digits, unless a token
/// is in `%.Ne` form, whose own mantissa gives its precision.
#[derive(Debug, Clone, Copy)]
pub struct Style {
    pub g_digits: i32,
}

impl Default for Style {
    fn default() -> Style {
        Style { g_digits: 6 }
    }
}

/// One unit in the last printed digit of `tok` (its value `x`).
fn unit(tok: &str, x: f64, style: Style) -> f64 {
    if let Some((mant, exp)) = tok.split_once(['e', 'E']) {
        if let (Some((_, dec)), Ok(e)) = (mant.split_once('.'), exp.parse::<i32>()) {
            // %.Ne keeps trailing zeros: its decimals are its precision
            if dec.len() as i32 >= style.g_digits {
                return 10f64.powi(e - dec.len() as i32);
            }
        }
    }
    if x == 0.0 {
        return 0.0;
    }
    let e = x.abs().log10().floor() as i32;
    10f64.powi(e - (style.g_digits - 1))
}

fn tokens(line: &str) -> Vec<&str> {
    line.split([' ', ',', '\t'])
        .filter(|t| !t.is_empty())
        .collect()
}

/// Lines sorted by their leading integer tokens (interaction files list pairs in storage order,
/// which differs between codes and worker layouts; particle files are in id order already).
fn canonical(text: &str, sort_rows: bool) -> Vec<&str> {
    let mut lines: Vec<&str> = text.lines().filter(|l| !l.trim().is_empty()).collect();
    // Files whose every row starts with an integer id or step (after an optional header) are
    // compared in that order: codes and layouts list particles and pairs in their storage order.
    let body = if lines
        .first()
        .is_some_and(|l| tokens(l).first().is_some_and(|t| t.parse::<f64>().is_err()))
    {
        1
    } else {
        0
    };
    let keyed = lines.len() > body
        && lines[body..]
            .iter()
            .all(|l| tokens(l).first().is_some_and(|t| t.parse::<i64>().is_ok()));
    if sort_rows || keyed {
        let key = |l: &&str| -> Vec<i64> {
            tokens(l)
                .iter()
                .take(2)
                .map_while(|t| t.parse::<i64>().ok())
                .collect()
        };
        lines[body..].sort_by_key(key);
    }
    lines
}

pub fn diff_text(a: &str, b: &str, style: Style, sort_rows: bool) -> FileDiff {
    let la = canonical(a, sort_rows);
    let lb = canonical(b, sort_rows);
    let mut structure = None;
    if la.len() != lb.len() {
        structure = Some(format!("{} lines vs {} lines", la.len(), lb.len()));
    }
    let ta: Vec<Vec<&str>> = la.iter().map(|l| tokens(l)).collect();
    let tb: Vec<Vec<&str>> = lb.iter().map(|l| tokens(l)).collect();
    // column magnitudes over both files
    let ncol = ta.iter().chain(&tb).map(|r| r.len()).max().unwrap_or(0);
    let mut scale = vec![0.0f64; ncol];
    for row in ta.iter().chain(&tb) {
        for (c, t) in row.iter().enumerate() {
            if let Ok(x) = t.parse::<f64>() {
                scale[c] = scale[c].max(x.abs());
            }
        }
    }
    let mut rows = Vec::new();
    for (k, (ra, rb)) in ta.iter().zip(&tb).enumerate() {
        let mut rd = RowDiff {
            exact: true,
            rel: 0.0,
            first: None,
        };
        if ra.len() != rb.len() {
            structure.get_or_insert(format!(
                "line {}: {} numbers vs {}",
                k + 1,
                ra.len(),
                rb.len()
            ));
            rd.exact = false;
            rd.rel = f64::INFINITY;
        }
        for (c, (x, y)) in ra.iter().zip(rb).enumerate() {
            match (x.parse::<f64>(), y.parse::<f64>()) {
                (Ok(u), Ok(v)) => {
                    let d = (u - v).abs();
                    let tol = unit(x, u, style).max(unit(y, v, style)) * (1.0 + 1e-9)
                        + NOISE_FLOOR * scale[c];
                    if scale[c] > 0.0 {
                        rd.rel = rd.rel.max(d / scale[c]);
                    }
                    if d > tol && rd.exact {
                        rd.exact = false;
                        rd.first = Some((c, x.to_string(), y.to_string()));
                    }
                }
                _ => {
                    if x != y {
                        structure.get_or_insert(format!("line {}: '{}' vs '{}'", k + 1, x, y));
                        rd.exact = false;
                        rd.rel = f64::INFINITY;
                    }
                }
            }
        }
        rows.push(rd);
    }
    FileDiff { rows, structure }
}

pub fn diff_files(a: &Path, b: &Path, style: Style, sort_rows: bool) -> Result<FileDiff, String> {
    let ta = std::fs::read_to_string(a).map_err(|e| format!("{}: {e}", a.display()))?;
    let tb = std::fs::read_to_string(b).map_err(|e| format!("{}: {e}", b.display()))?;
    Ok(diff_text(&ta, &tb, style, sort_rows))
}

/// The outputs of one case, grouped into series: a series is either one file whose rows are saves
/// (SUM, MAX, RAW_SERIES, monitor CSVs) or the files `name.<k>.dat` of one per-save saver, whose
/// k-th file is the k-th save.
#[derive(Debug, Clone)]
pub struct Series {
    pub name: String,
    /// Files in save order.
    pub files: Vec<String>,
}

pub fn series_in(dir: &Path, skip: &dyn Fn(&str) -> bool) -> Result<Vec<Series>, String> {
    let mut names: Vec<String> = std::fs::read_dir(dir)
        .map_err(|e| format!("{}: {e}", dir.display()))?
        .filter_map(|e| e.ok())
        .filter(|e| e.path().is_file())
        .map(|e| e.file_name().to_string_lossy().into_owned())
        .filter(|n| !skip(n))
        .collect();
    names.sort();
    let mut per_save: std::collections::BTreeMap<String, Vec<(u64, String)>> = Default::default();
    let mut out = Vec::new();
    for n in names {
        let parts: Vec<&str> = n.rsplitn(3, '.').collect();
        if parts.len() == 3 && (parts[0] == "dat" || parts[0] == "dx") {
            if let Ok(k) = parts[1].parse::<u64>() {
                per_save
                    .entry(parts[2].to_string())
                    .or_default()
                    .push((k, n.clone()));
                continue;
            }
        }
        out.push(Series {
            name: n.clone(),
            files: vec![n],
        });
    }
    for (name, mut v) in per_save {
        v.sort();
        out.push(Series {
            name,
            files: v.into_iter().map(|(_, f)| f).collect(),
        });
    }
    Ok(out)
}

/// Row-level view of a series comparison: for a single-file series the file's rows, for a
/// per-save series one entry per save (exact iff the whole file is, rel = the file's max).
pub fn diff_series(s: &Series, a: &Path, b: &Path, style: Style) -> Result<FileDiff, String> {
    if s.files.len() == 1 && !s.files[0].ends_with(".0.dat") {
        let f = &s.files[0];
        return diff_files(&a.join(f), &b.join(f), style, false);
    }
    let mut rows = Vec::new();
    let mut structure = None;
    for f in &s.files {
        let pb = b.join(f);
        if !pb.exists() {
            structure.get_or_insert(format!("{f} is missing"));
            rows.push(RowDiff {
                exact: false,
                rel: f64::INFINITY,
                first: None,
            });
            continue;
        }
        let d = diff_files(&a.join(f), &pb, style, true)?;
        if let Some(m) = &d.structure {
            structure.get_or_insert(format!("{f}: {m}"));
        }
        let first = d.rows.iter().find_map(|r| r.first.clone());
        rows.push(RowDiff {
            exact: d.structure.is_none() && d.first_inexact().is_none(),
            rel: d.max_rel(),
            first,
        });
    }
    Ok(FileDiff { rows, structure })
}
