//! Reading a collapse run folder (`run.json`, the .geo, `snap.N.dat`, `energy.csv`, `flux.csv`,
//! `flux_layers.csv`) for `esys-rs analyze`, checking everything before it is used: a folder may
//! hold files cut short by a full disk, garbled by hand, or left over from another run, and every
//! such file must give an error naming the file (and its line and field, where there is one)
//! rather than a panic, a huge allocation or a report built on nonsense. The numbers are checked
//! here once, so the analysis itself may index and divide freely.

use crate::error::{Error, Result, Source, Span};
use crate::input::geo::read_geo;
use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::sync::Arc;

/// Bins of a height profile (floor_length / 2 r_max, li / 2 r_max) at most: far above any real
/// run, it keeps a wrong unit or a garbled length from allocating gigabytes.
pub const MAX_PROFILE_BINS: usize = 1_000_000;
/// Sections (flux planes) the report can name, A to Z.
pub const MAX_SECTIONS: u64 = 26;
/// Layers per flux plane at most (a run's `layers`).
pub const MAX_LAYERS: u64 = 1_000_000;
/// Step numbers beyond 2^53 are not exact in the f64 of the JSON and CSV files.
const MAX_STEP: u64 = 1 << 53;

#[derive(Debug, Clone, Copy)]
pub struct Grain {
    pub id: i64,
    pub x: f64,
    pub y: f64,
    pub z: f64,
    pub v: [f64; 3],
    pub r: f64,
    pub m: f64,
}

pub struct Snapshot {
    pub step: i64,
    pub t: f64,
    pub grains: Vec<Grain>,
}

/// One line of `energy.csv` (the columns the analysis uses).
#[derive(Debug, Clone, Copy)]
pub struct EnergyRow {
    pub step: f64,
    pub ep: f64,
    pub ek_trans: f64,
    pub ek_rot: f64,
    pub d_slip: f64,
    pub d_rolling: f64,
    pub d_contact_damping: f64,
    pub d_global_damping: f64,
    pub e_numerical: f64,
    pub e0: f64,
    pub closure_rel: f64,
}

/// One line of `flux.csv`; momenta in the deck (ESyS) frame.
#[derive(Debug, Clone, Copy)]
pub struct FluxRow {
    pub step: f64,
    pub plane: usize,
    pub position: f64,
    pub height: f64,
    pub mass: f64,
    pub ek_trans: f64,
    pub ek_rot: f64,
    pub py: f64,
    pub pz: f64,
}

/// One line of `flux_layers.csv`.
#[derive(Debug, Clone, Copy)]
pub struct LayerRow {
    pub step: f64,
    pub plane: usize,
    pub layer: usize,
    pub mass: f64,
    pub ek_trans: f64,
    pub ek_rot: f64,
    pub pz: f64,
}

/// A run directory, loaded and checked: `snaps` is never empty, `li`, `hi`, `g`, `dt`, `r_max`,
/// `mass`, `tscale`, `floor_length` are finite and > 0, and the profile bins are bounded.
pub struct Run {
    pub dir: PathBuf,
    pub meta: serde_json::Value,
    pub li: f64,
    pub hi: f64,
    pub floor_top: f64,
    pub floor_length: f64,
    pub g: f64,
    pub dt: f64,
    pub t0: i64,
    pub tscale: f64,
    pub r_max: f64,
    pub mass: f64,
    pub n_particles: usize,
    pub n_layers: usize,
    pub snaps: Vec<Snapshot>,
    pub energy: Vec<EnergyRow>,
    pub flux: Vec<FluxRow>,
    pub layers: Vec<LayerRow>,
    pub flux_interval: f64,
}

/// `path: msg`, for a problem with a whole file or a key of run.json.
fn bad(path: &Path, msg: impl std::fmt::Display) -> Error {
    Error::msg(format!("{}: {msg}", path.display()))
}

/// A text file, or a clear error (a garbled binary file is not "cannot open").
fn read_text(path: &Path) -> Result<Arc<Source>> {
    let bytes = std::fs::read(path).map_err(|e| Error::io(path, &e))?;
    let text = String::from_utf8(bytes).map_err(|e| {
        bad(
            path,
            format!(
                "not a text file (invalid UTF-8 at byte {})",
                e.utf8_error().valid_up_to()
            ),
        )
    })?;
    Ok(Source::new(path.display().to_string(), text))
}

/// `read_text`, or `None` when the file does not exist (real ESyS-Particle writes no budget).
fn read_optional(path: &Path) -> Result<Option<Arc<Source>>> {
    if std::fs::symlink_metadata(path).is_err() {
        return Ok(None);
    }
    read_text(path).map(Some)
}

/// The lines of a text with the byte offset of each (without its line end).
fn lines(text: &str) -> impl Iterator<Item = (usize, &str)> {
    let mut at = 0;
    text.split_inclusive('\n').map(move |l| {
        let start = at;
        at += l.len();
        (start, l.trim_end_matches(['\n', '\r']))
    })
}

/// The byte offset of `part` inside `whole` (a sub-slice of it).
fn offset_in(whole: &str, part: &str) -> usize {
    part.as_ptr() as usize - whole.as_ptr() as usize
}

/// A number field: finite, or an error at its place.
fn number(src: &Arc<Source>, at: usize, field: &str, what: &str) -> Result<f64> {
    match field.parse::<f64>() {
        Ok(v) if v.is_finite() => Ok(v),
        Ok(_) => Err(Error::at(
            &Span::new(src, at, at + field.len()),
            format!("{what} is not finite ('{field}')"),
        )),
        Err(_) => Err(Error::at(
            &Span::new(src, at, at + field.len().max(1)),
            format!("expected a number ({what}), found '{field}'"),
        )),
    }
}

/// A numeric CSV: '#' lines are comments, the first other line the header.
struct Table {
    src: Arc<Source>,
    header: Vec<String>,
    header_span: (usize, usize),
    /// Each row's values, with the byte range of each field.
    rows: Vec<Vec<(f64, usize, usize)>>,
    comments: String,
}

impl Table {
    fn parse(src: Arc<Source>) -> Result<Table> {
        let mut t = Table {
            src: src.clone(),
            header: Vec::new(),
            header_span: (0, 0),
            rows: Vec::new(),
            comments: String::new(),
        };
        let text = &src.text;
        for (at, line) in lines(text) {
            if line.starts_with('#') {
                t.comments.push_str(line);
                t.comments.push('\n');
            } else if line.trim().is_empty() {
                continue;
            } else if t.header.is_empty() {
                t.header = line.split(',').map(|s| s.trim().to_string()).collect();
                t.header_span = (at, at + line.len());
            } else {
                t.rows.push(t.row(at, line)?);
            }
        }
        if t.header.is_empty() {
            return Err(Error::msg(format!("{}: empty: no header line", src.name)));
        }
        Ok(t)
    }

    fn row(&self, at: usize, line: &str) -> Result<Vec<(f64, usize, usize)>> {
        let fields: Vec<&str> = line.split(',').map(str::trim).collect();
        // the count first: a line cut short is the usual way a CSV goes bad
        if fields.len() != self.header.len() {
            return Err(Error::at(
                &Span::new(&self.src, at, at + line.len()),
                format!(
                    "expected {} columns as in the header, found {} (a line cut short?)",
                    self.header.len(),
                    fields.len()
                ),
            ));
        }
        let mut vals = Vec::with_capacity(fields.len());
        for (f, name) in fields.iter().zip(&self.header) {
            let start = at + offset_in(line, f);
            vals.push((number(&self.src, start, f, name)?, start, start + f.len()));
        }
        Ok(vals)
    }

    /// The index of a column the analysis needs.
    fn col(&self, name: &str) -> Result<usize> {
        self.header.iter().position(|h| h == name).ok_or_else(|| {
            Error::at(
                &Span::new(&self.src, self.header_span.0, self.header_span.1),
                format!("missing column '{name}'"),
            )
        })
    }

    /// The indices of several columns.
    fn cols<const N: usize>(&self, names: [&str; N]) -> Result<[usize; N]> {
        let mut out = [0; N];
        for (o, n) in out.iter_mut().zip(names) {
            *o = self.col(n)?;
        }
        Ok(out)
    }

    /// A whole number in `0..limit` in `row` at column `c`, or an error at the field.
    fn index(
        &self,
        row: &[(f64, usize, usize)],
        c: usize,
        what: &str,
        limit: u64,
    ) -> Result<usize> {
        // `c` comes from `col` and every row has the header's length (`Table::row`)
        let (v, s, e) = row[c];
        if v >= 0.0 && v.fract() == 0.0 && v < limit as f64 {
            Ok(v as usize)
        } else {
            Err(Error::at(
                &Span::new(&self.src, s, e),
                format!("{what} must be a whole number in 0..{limit}, found {v}"),
            ))
        }
    }
}

fn energy_rows(t: &Table, t0: i64) -> Result<Vec<EnergyRow>> {
    let c = t.cols([
        "step",
        "Ep",
        "Ek_trans",
        "Ek_rot",
        "D_slip",
        "D_rolling",
        "D_contact_damping",
        "D_global_damping",
        "E_numerical",
        "E0",
        "closure_rel",
    ])?;
    let mut out = Vec::new();
    for r in &t.rows {
        let v = |k: usize| r[c[k]].0;
        t.index(r, c[0], "step", MAX_STEP)?;
        if v(0) < t0 as f64 {
            continue;
        }
        out.push(EnergyRow {
            step: v(0),
            ep: v(1),
            ek_trans: v(2),
            ek_rot: v(3),
            d_slip: v(4),
            d_rolling: v(5),
            d_contact_damping: v(6),
            d_global_damping: v(7),
            e_numerical: v(8),
            e0: v(9),
            closure_rel: v(10),
        });
    }
    Ok(out)
}

fn flux_rows(t: &Table) -> Result<Vec<FluxRow>> {
    let c = t.cols([
        "step", "plane", "position", "height", "mass", "ek_trans", "ek_rot", "py", "pz",
    ])?;
    let mut out = Vec::new();
    for r in &t.rows {
        let v = |k: usize| r[c[k]].0;
        t.index(r, c[0], "step", MAX_STEP)?;
        out.push(FluxRow {
            step: v(0),
            plane: t.index(r, c[1], "plane", MAX_SECTIONS)?,
            position: v(2),
            height: v(3),
            mass: v(4),
            ek_trans: v(5),
            ek_rot: v(6),
            py: v(7),
            pz: v(8),
        });
    }
    Ok(out)
}

fn layer_rows(t: &Table, n_layers: usize) -> Result<Vec<LayerRow>> {
    let c = t.cols(["step", "plane", "layer", "mass", "ek_trans", "ek_rot", "pz"])?;
    let mut out = Vec::new();
    for r in &t.rows {
        let v = |k: usize| r[c[k]].0;
        t.index(r, c[0], "step", MAX_STEP)?;
        out.push(LayerRow {
            step: v(0),
            plane: t.index(r, c[1], "plane", MAX_SECTIONS)?,
            layer: t.index(
                r,
                c[2],
                "layer (below run.json's 'layers')",
                n_layers as u64,
            )?,
            mass: v(3),
            ek_trans: v(4),
            ek_rot: v(5),
            pz: v(6),
        });
    }
    Ok(out)
}

/// The sampling interval of flux.csv (`# interval_s=...`): finite and > 0.
fn flux_interval(t: &Table) -> Result<f64> {
    let iv = t
        .comments
        .split("interval_s=")
        .nth(1)
        .and_then(|s| s.split_whitespace().next())
        .and_then(|s| s.parse::<f64>().ok());
    match iv {
        Some(v) if v.is_finite() && v > 0.0 => Ok(v),
        _ => Err(Error::msg(format!(
            "{}: no '# interval_s=<seconds>' comment with a positive sampling interval",
            t.src.name
        ))),
    }
}

/// run.json, parsed: a JSON object, or an error at the place serde_json stopped.
fn read_meta(path: &Path) -> Result<serde_json::Value> {
    let src = read_text(path)?;
    let meta: serde_json::Value = serde_json::from_str(&src.text).map_err(|e| {
        let msg = e.to_string();
        let msg = msg.rfind(" at line ").map_or(msg.as_str(), |i| &msg[..i]);
        let at = json_offset(&src.text, e.line(), e.column());
        Error::at(&Span::new(&src, at, at), format!("not valid JSON: {msg}"))
    })?;
    if !meta.is_object() {
        return Err(bad(path, "expected a JSON object { ... }"));
    }
    if meta.get("frame").and_then(|v| v.as_str()) != Some("esys") {
        return Err(bad(path, "expected \"frame\": \"esys\""));
    }
    Ok(meta)
}

/// The byte offset of serde_json's 1-based (line, column), kept on a character boundary.
fn json_offset(text: &str, line: usize, column: usize) -> usize {
    let start = lines(text)
        .nth(line.saturating_sub(1))
        .map_or(text.len(), |l| l.0);
    let mut at = (start + column.saturating_sub(1)).min(text.len());
    while !text.is_char_boundary(at) {
        at -= 1;
    }
    at
}

/// A number of run.json (`None` when absent), finite, or an error.
fn opt_num(meta: &serde_json::Value, key: &str, path: &Path) -> Result<Option<f64>> {
    match meta.get(key) {
        None | Some(serde_json::Value::Null) => Ok(None),
        Some(v) => match v.as_f64() {
            Some(x) if x.is_finite() => Ok(Some(x)),
            _ => Err(bad(
                path,
                format!("'{key}' must be a finite number, found {v}"),
            )),
        },
    }
}

fn num(meta: &serde_json::Value, key: &str, path: &Path) -> Result<f64> {
    opt_num(meta, key, path)?.ok_or_else(|| bad(path, format!("missing number '{key}'")))
}

fn positive(meta: &serde_json::Value, key: &str, path: &Path) -> Result<f64> {
    let v = num(meta, key, path)?;
    if v > 0.0 {
        Ok(v)
    } else {
        Err(bad(path, format!("'{key}' must be > 0, found {v}")))
    }
}

/// A whole number of run.json in `lo..=hi`.
fn whole(v: f64, key: &str, lo: u64, hi: u64, path: &Path) -> Result<u64> {
    if v.fract() == 0.0 && v >= lo as f64 && v <= hi as f64 {
        Ok(v as u64)
    } else {
        Err(bad(
            path,
            format!("'{key}' must be a whole number in {lo}..={hi}, found {v}"),
        ))
    }
}

/// The bins of width `bin` over [0, xmax), if their number is bounded by [`MAX_PROFILE_BINS`].
pub fn profile_bins(xmax: f64, bin: f64) -> Option<usize> {
    let n = (xmax / bin).ceil();
    (xmax > 0.0 && bin > 0.0 && n.is_finite() && n <= MAX_PROFILE_BINS as f64).then_some(n as usize)
}

/// Radius of each particle id of the run's .geo, and the column mass (tag 2).
struct Particles {
    radius: HashMap<i64, f64>,
    r_max: f64,
    mass: f64,
    count: usize,
    path: PathBuf,
}

fn particles(dir: &Path, meta: &serde_json::Value, mpath: &Path, rho: f64) -> Result<Particles> {
    let geo_name = match meta.get("geo") {
        Some(serde_json::Value::String(s)) => s,
        None => return Err(bad(mpath, "missing \"geo\" (the .geo file name)")),
        Some(v) => return Err(bad(mpath, format!("'geo' must be a file name, found {v}"))),
    };
    let path = dir.join(geo_name);
    let geo = read_geo(&path)?;
    let mut p = Particles {
        radius: HashMap::new(),
        r_max: 0.0,
        mass: 0.0,
        count: geo.particles.len(),
        path,
    };
    for g in &geo.particles {
        p.radius.insert(g.id, g.radius);
        p.r_max = p.r_max.max(g.radius);
        if g.tag == 2 {
            p.mass += rho * 4.0 / 3.0 * std::f64::consts::PI * g.radius.powi(3);
        }
    }
    if !(p.mass > 0.0 && p.mass.is_finite() && p.r_max > 0.0 && p.r_max.is_finite()) {
        return Err(bad(
            &p.path,
            format!(
                "no column particles (tag 2) with a finite mass (total {})",
                p.mass
            ),
        ));
    }
    Ok(p)
}

/// One snapshot file: `id x y z vx vy vz` per line (ESyS frame), converted to the case frame.
fn read_snapshot(path: &Path, parts: &Particles, rho: f64) -> Result<Vec<Grain>> {
    let src = read_text(path)?;
    let mut grains = Vec::new();
    for (at, line) in lines(&src.text) {
        if line.trim().is_empty() {
            continue;
        }
        let fields: Vec<&str> = line.split_whitespace().collect();
        if fields.len() != 7 {
            return Err(Error::at(
                &Span::new(&src, at, at + line.len()),
                format!(
                    "expected 7 numbers 'id x y z vx vy vz', found {} (a line cut short?)",
                    fields.len()
                ),
            ));
        }
        let mut v = [0.0; 7];
        for (k, f) in fields.iter().enumerate() {
            v[k] = number(&src, at + offset_in(line, f), f, "id x y z vx vy vz")?;
        }
        let id_at = at + offset_in(line, fields[0]);
        let r = (v[0].fract() == 0.0)
            .then(|| parts.radius.get(&(v[0] as i64)))
            .flatten()
            .ok_or_else(|| {
                Error::at(
                    &Span::new(&src, id_at, id_at + fields[0].len()),
                    format!("particle {} is not in {}", fields[0], parts.path.display()),
                )
            })?;
        // ESyS frame (X' periodic, Y' up, Z' run-out) -> case frame (x run-out, y, z up)
        grains.push(Grain {
            id: v[0] as i64,
            x: v[3],
            y: v[1],
            z: v[2],
            v: [v[6], v[4], v[5]],
            r: *r,
            m: rho * 4.0 / 3.0 * std::f64::consts::PI * r * r * r,
        });
    }
    if grains.is_empty() {
        return Err(bad(path, "no particles (an empty or cut-short snapshot)"));
    }
    Ok(grains)
}

/// `snap.0.dat`, `snap.1.dat`, ... up to the first missing one.
fn read_snapshots(
    dir: &Path,
    t0: u64,
    incr: u64,
    dt: f64,
    parts: &Particles,
    rho: f64,
) -> Result<Vec<Snapshot>> {
    let mut snaps = Vec::new();
    for k in 0u64.. {
        let sp = dir.join(format!("snap.{k}.dat"));
        if std::fs::symlink_metadata(&sp).is_err() {
            break;
        }
        let step = k
            .checked_mul(incr)
            .and_then(|s| s.checked_add(t0))
            .filter(|&s| s <= MAX_STEP)
            .ok_or_else(|| bad(&sp, "its step (collapse_step + N snap_incr) exceeds 2^53"))?;
        snaps.push(Snapshot {
            step: step as i64,
            t: (step - t0) as f64 * dt,
            grains: read_snapshot(&sp, parts, rho)?,
        });
    }
    if snaps.is_empty() {
        return Err(bad(dir, "no snap.N.dat snapshots: was the collapse run?"));
    }
    Ok(snaps)
}

/// The optional esys-rs outputs: energy budget, section fluxes and their layers.
type Extras = (Vec<EnergyRow>, Vec<FluxRow>, Vec<LayerRow>, f64);

fn read_extras(dir: &Path, t0: i64, n_layers: usize) -> Result<Extras> {
    let energy = match read_optional(&dir.join("energy.csv"))? {
        Some(src) => energy_rows(&Table::parse(src)?, t0)?,
        None => Vec::new(),
    };
    let (flux, interval) = match read_optional(&dir.join("flux.csv"))? {
        Some(src) => {
            let t = Table::parse(src)?;
            let rows = flux_rows(&t)?;
            let iv = if rows.is_empty() {
                0.0
            } else {
                flux_interval(&t)?
            };
            (rows, iv)
        }
        None => (Vec::new(), 0.0),
    };
    let layers = match read_optional(&dir.join("flux_layers.csv"))? {
        Some(src) => layer_rows(&Table::parse(src)?, n_layers)?,
        None => Vec::new(),
    };
    Ok((energy, flux, layers, interval))
}

impl Run {
    pub fn load(dir: &Path) -> Result<Run> {
        let mpath = dir.join("run.json");
        let meta = read_meta(&mpath)?;
        let li = positive(&meta, "li", &mpath)?;
        let floor_top = num(&meta, "floor_top", &mpath)?;
        let g = positive(&meta, "g", &mpath)?;
        let rho = positive(&meta, "rho", &mpath)?;
        let dt = positive(&meta, "dt", &mpath)?;
        let t0 = whole(
            num(&meta, "collapse_step", &mpath)?,
            "collapse_step",
            0,
            MAX_STEP,
            &mpath,
        )?;
        let incr = whole(
            num(&meta, "snap_incr", &mpath)?,
            "snap_incr",
            1,
            MAX_STEP,
            &mpath,
        )?;
        let floor_length = match opt_num(&meta, "floor_length", &mpath)? {
            Some(v) if v > 0.0 => v,
            Some(v) => {
                return Err(bad(
                    &mpath,
                    format!("'floor_length' must be > 0, found {v}"),
                ))
            }
            None => 10.0 * li,
        };
        let n_layers = match opt_num(&meta, "layers", &mpath)? {
            Some(v) => whole(v, "layers", 1, MAX_LAYERS, &mpath)? as usize,
            None => 5,
        };
        let parts = particles(dir, &meta, &mpath, rho)?;
        let bin = 2.0 * parts.r_max;
        for (name, len) in [("floor_length", floor_length), ("li", li)] {
            if profile_bins(len, bin).is_none() {
                return Err(bad(
                    &mpath,
                    format!(
                        "{name} / (2 r_max) = {len} / {bin} = {:.3e} profile bins, more than {MAX_PROFILE_BINS}: check the units",
                        len / bin
                    ),
                ));
            }
        }
        let snaps = read_snapshots(dir, t0, incr, dt, &parts, rho)?;
        // read_snapshots returns at least one
        let hi = snaps[0]
            .grains
            .iter()
            .map(|g| g.z + g.r)
            .fold(f64::NEG_INFINITY, f64::max)
            - floor_top;
        if !(hi > 0.0 && hi.is_finite()) {
            return Err(bad(
                &dir.join("snap.0.dat"),
                format!("the column does not reach above the floor top ({floor_top}): Hi = {hi}"),
            ));
        }
        let (energy, flux, layers, flux_interval) = read_extras(dir, t0 as i64, n_layers)?;
        Ok(Run {
            dir: dir.to_path_buf(),
            li,
            hi,
            floor_top,
            floor_length,
            g,
            dt,
            t0: t0 as i64,
            tscale: (hi / g).sqrt(),
            r_max: parts.r_max,
            mass: parts.mass,
            n_particles: parts.count,
            n_layers,
            snaps,
            energy,
            flux,
            layers,
            flux_interval,
            meta,
        })
    }

    /// The last snapshot (`load` makes sure there is one; an empty one for a hand-built `Run`).
    pub fn last(&self) -> &Snapshot {
        static NONE: Snapshot = Snapshot {
            step: 0,
            t: 0.0,
            grains: Vec::new(),
        };
        self.snaps.last().unwrap_or(&NONE)
    }

    pub fn big_t(&self, t: f64) -> f64 {
        t / self.tscale
    }

    /// T of a CSV step.
    pub fn step_t(&self, step: f64) -> f64 {
        self.big_t((step - self.t0 as f64) * self.dt)
    }
}
