//! ESyS field savers (Fields/*FieldMaster.cpp; dossier §6.3), byte-compatible text.
//!
//! Save times: `begin <= t <= end` and `(t - begin) % incr == 0`, t = 0 included (written before any
//! force is computed). SUM/MAX/RAW_SERIES append one line per save to `fileName`; the per-save
//! formats write `fileName.<k>.dat` with k the save counter (0, 1, 2, ... — the installed ESyS
//! numbers by counter, not by step). Numbers: `ostream <<` at precision 6 (`%g`), except the
//! interaction-scalar SUM and the wall RAW_SERIES, which use `%.10e`. A (field kind, format)
//! combination for which ESyS writes nothing is rejected by [`check_format`] with a message,
//! instead of ESyS's silent empty output. Unlike ESyS, a SUM file left by an earlier run is
//! replaced, not appended to.

use super::fmt::{fmt_e, g6};
use crate::error::{Error, Result};
use crate::interactions::{Contact, PairGroup};
use crate::math::Vec3;
use crate::model::particles::{tag_matches, Particles};
use crate::model::walls::Wall;
use std::fmt::Write as _;
use std::io::Write as _;
use std::path::{Path, PathBuf};

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Format {
    Sum,
    Max,
    RawSeries,
    Raw,
    Raw2,
    RawWithId,
    RawWithPosId,
    Dx,
}

impl Format {
    pub fn parse(s: &str) -> Option<Format> {
        Some(match s {
            "SUM" => Format::Sum,
            "MAX" => Format::Max,
            "RAW_SERIES" => Format::RawSeries,
            "RAW" => Format::Raw,
            "RAW2" => Format::Raw2,
            "RAW_WITH_ID" => Format::RawWithId,
            "RAW_WITH_POS_ID" => Format::RawWithPosId,
            "DX" => Format::Dx,
            _ => return None,
        })
    }
    /// Formats written as one line per save into a single file.
    fn is_series(self) -> bool {
        matches!(self, Format::Sum | Format::Max | Format::RawSeries)
    }
}

#[derive(Debug, Clone)]
pub enum Source {
    ParticleScalar {
        field: String,
        tag: Option<(i64, i64)>,
    },
    ParticleVector {
        field: String,
        tag: Option<(i64, i64)>,
    },
    InteractionScalar {
        group: String,
        field: String,
        /// `TaggedInteractionScalarFieldSaverPrms`: a pair counts if either particle's tag
        /// matches (measured: SUM and RAW keep only those; the other formats write every pair).
        tag: Option<(i64, i64)>,
    },
    InteractionVector {
        group: String,
        field: String,
    },
    Wall {
        walls: Vec<String>,
        field: String,
    },
}

pub const PARTICLE_SCALARS: &[&str] = &[
    "id",
    "tag",
    "e_kin",
    "e_kin_rot",
    "e_kin_linear",
    "radius",
    "v_abs",
    "mass",
    "temperature",
];
pub const PARTICLE_VECTORS: &[&str] = &[
    "displacement",
    "velocity",
    "ang_velocity",
    "position",
    "force",
    "moment",
];
pub const INTERACTION_SCALARS: &[&str] = &[
    "potential_energy",
    "count",
    "slipping",
    "sticking",
    "dissipated_energy",
];
pub const INTERACTION_VECTORS: &[&str] = &["force", "normal_force", "tangential_force"];
pub const WALL_FIELDS: &[&str] = &["Force", "Position"];

/// Which formats ESyS actually writes for each field kind (dossier §6.3, measured).
pub fn check_format(src: &Source, f: Format) -> std::result::Result<(), String> {
    use Format::*;
    let ok = match src {
        Source::ParticleScalar { .. } => matches!(f, Sum | Max | RawSeries | RawWithPosId | Dx),
        Source::ParticleVector { .. } => matches!(f, Sum | Max | RawSeries | Raw2 | RawWithId | Dx),
        Source::InteractionScalar { .. } => {
            matches!(f, Sum | Max | Raw | Raw2 | RawWithId | RawWithPosId)
        }
        Source::InteractionVector { .. } => matches!(f, Sum | Raw2 | RawWithId | RawWithPosId),
        Source::Wall { .. } => matches!(f, RawSeries),
    };
    if ok {
        Ok(())
    } else {
        Err("ESyS-Particle 2.3.5 writes nothing for this field kind in this format".into())
    }
}

pub struct Saver {
    pub source: Source,
    pub file_name: String,
    pub format: Format,
    pub when: super::Schedule,
    count: u64,
    series: Option<std::io::BufWriter<std::fs::File>>,
    /// `createFieldSaver(MaxTriggerPrms(...), prms)`: save only around events.
    pub trigger: Option<Trigger>,
}

/// ESyS's max trigger (measured: reference_data/esys/findings/trigger.md). At every due step the
/// trigger value is the largest norm of the saved vector field over the selected particles.
/// Outside an event each save goes into a ring of `buffer` slots (the next slot each time). An
/// event starts when the value exceeds `on`: the ring is written from the current slot on,
/// wrapping round (so the current save first, then the older ones oldest first, as slots hold
/// them); every later save is written and kept out of the ring; a save whose value is not above
/// `off` starts a tail of `tail` more saves (a value above `on` cancels it), after which the
/// event ends. A tail of 0 never ends (ESyS's count wraps round, measured). Event k (from 1)
/// writes `<fileName>.<k>` (series formats: one file per event) or `<fileName>.<k>.<n>.dat`
/// (one file per save, n counting every save written so far).
#[derive(Debug, Clone)]
pub struct Trigger {
    pub on: f64,
    pub off: f64,
    pub tail: usize,
    ring: Vec<Option<String>>,
    slot: usize,
    /// The running event: its number, and the tail left once the value fell (none while on).
    event: Option<(u64, Option<usize>)>,
    events: u64,
}

impl Trigger {
    pub fn new(on: f64, off: f64, buffer: usize, tail: usize) -> Trigger {
        Trigger {
            on,
            off,
            tail,
            ring: vec![None; buffer.max(1)],
            slot: 0,
            event: None,
            events: 0,
        }
    }

    /// The texts to write now, for the event they belong to, and whether the event starts.
    fn step(&mut self, value: f64, text: String) -> Option<(u64, bool, Vec<String>)> {
        match self.event {
            None => {
                let n = self.ring.len();
                self.ring[self.slot] = Some(text);
                let from = self.slot;
                self.slot = (self.slot + 1) % n;
                // (NaN never triggers)
                if value.partial_cmp(&self.on) != Some(std::cmp::Ordering::Greater) {
                    return None;
                }
                self.events += 1;
                self.event = Some((self.events, None));
                let out = (0..n)
                    .filter_map(|k| self.ring[(from + k) % n].clone())
                    .collect();
                Some((self.events, true, out))
            }
            Some((k, tail)) => {
                let tail = if value > self.on {
                    None
                } else {
                    match tail {
                        // ESyS decrements before it compares: from 0 it never gets there
                        Some(1) => {
                            self.event = None;
                            return Some((k, false, vec![text]));
                        }
                        Some(t) => Some(t.wrapping_sub(1)),
                        None if value.partial_cmp(&self.off)
                            != Some(std::cmp::Ordering::Greater) =>
                        {
                            Some(self.tail)
                        }
                        None => None,
                    }
                };
                self.event = Some((k, tail));
                Some((k, false, vec![text]))
            }
        }
    }
}

/// What savers read: the world after a step.
pub struct View<'a> {
    pub p: &'a Particles,
    pub pairs: &'a [PairGroup],
    pub walls: &'a [Wall],
    pub rotational: bool,
    /// RotThermalSpheres and RotSphereVis: the time step (their savers' quirks, see
    /// [`particle_scalar`]).
    pub thermal: Option<i64>,
}

impl Saver {
    pub fn new(
        source: Source,
        file_name: String,
        format: Format,
        begin: i64,
        end: i64,
        incr: i64,
    ) -> Saver {
        Saver {
            source,
            file_name,
            format,
            when: super::Schedule::new(begin, end, incr),
            count: 0,
            series: None,
            trigger: None,
        }
    }

    pub fn due(&self, t: i64) -> bool {
        self.when.due(t)
    }

    /// Write one save. `dir` is the run's working directory; created files are pushed to `created`.
    pub fn save(&mut self, v: &View, dir: &Path, created: &mut Vec<PathBuf>) -> Result<()> {
        let text = self.render(v)?;
        if self.trigger.is_some() {
            return self.save_triggered(v, text, dir, created);
        }
        if self.format.is_series() {
            if self.series.is_none() {
                let path = dir.join(&self.file_name);
                let existed = path.symlink_metadata().is_ok();
                let f = std::fs::File::create(&path).map_err(|e| Error::io(&path, &e))?;
                super::record_new(&path, existed, created);
                self.series = Some(std::io::BufWriter::new(f));
            }
            let w = self.series.as_mut().expect("opened above");
            w.write_all(text.as_bytes())
                .map_err(|e| Error::write(&dir.join(&self.file_name), &e))?;
        } else {
            let suffix = if self.format == Format::Dx {
                "dx"
            } else {
                "dat"
            };
            let path = dir.join(format!("{}.{}.{}", self.file_name, self.count, suffix));
            super::write_whole(&path, text.as_bytes(), created)?;
        }
        self.count += 1;
        Ok(())
    }

    fn save_triggered(
        &mut self,
        v: &View,
        text: String,
        dir: &Path,
        created: &mut Vec<PathBuf>,
    ) -> Result<()> {
        let value = match &self.source {
            Source::ParticleVector { field, tag } => selected(v.p, *tag)
                .iter()
                .map(|&i| particle_vector(v, field, i).norm())
                .fold(f64::NEG_INFINITY, f64::max),
            _ => f64::NEG_INFINITY,
        };
        let t = self.trigger.as_mut().expect("checked by save");
        let Some((k, starts, texts)) = t.step(value, text) else {
            return Ok(());
        };
        for (m, text) in texts.into_iter().enumerate() {
            let n = self.count;
            self.count += 1;
            let fresh = starts && m == 0;
            if self.format.is_series() {
                let path = dir.join(format!("{}.{k}", self.file_name));
                let existed = path.symlink_metadata().is_ok();
                let mut f = std::fs::OpenOptions::new()
                    .create(true)
                    .append(!fresh)
                    .write(true)
                    .truncate(fresh)
                    .open(&path)
                    .map_err(|e| Error::io(&path, &e))?;
                if fresh {
                    super::record_new(&path, existed, created);
                }
                f.write_all(text.as_bytes())
                    .map_err(|e| Error::write(&path, &e))?;
            } else {
                let path = dir.join(format!("{}.{k}.{n}.dat", self.file_name));
                super::write_whole(&path, text.as_bytes(), created)?;
            }
        }
        Ok(())
    }

    pub fn flush(&mut self) -> Result<()> {
        if let Some(w) = self.series.as_mut() {
            w.flush()
                .map_err(|e| Error::write(Path::new(&self.file_name), &e))?;
        }
        Ok(())
    }

    fn render(&self, v: &View) -> Result<String> {
        let mut s = String::new();
        match &self.source {
            Source::ParticleScalar { field, tag } => {
                let sel = selected(v.p, *tag);
                let vals: Vec<f64> = sel.iter().map(|&i| particle_scalar(v, field, i)).collect();
                match self.format {
                    Format::Sum => writeln!(s, "{}", g6(vals.iter().fold(0.0, |a, b| a + b))),
                    Format::Max => writeln!(
                        s,
                        "{}",
                        g6(if vals.is_empty() {
                            0.0
                        } else {
                            vals.iter().cloned().fold(f64::NEG_INFINITY, f64::max)
                        })
                    ),
                    Format::RawSeries => {
                        for x in &vals {
                            let _ = write!(s, "{}  ", g6(*x));
                        }
                        writeln!(s)
                    }
                    Format::RawWithPosId => {
                        for (&i, x) in sel.iter().zip(&vals) {
                            let _ = writeln!(
                                s,
                                "{} {} {} {}",
                                v.p.id[i],
                                vec6(&v.p.pos[i]),
                                g6(v.p.radius[i]),
                                g6(*x)
                            );
                        }
                        Ok(())
                    }
                    Format::Dx => {
                        dx_header(&mut s, sel.len(), field, "scalar");
                        for (&i, x) in sel.iter().zip(&vals) {
                            let _ = writeln!(s, "{} {}", vec6(&v.p.pos[i]), g6(*x));
                        }
                        Ok(())
                    }
                    _ => unreachable!("checked by check_format"),
                }
                .expect("writing to a String cannot fail");
            }
            Source::ParticleVector { field, tag } => {
                let sel = selected(v.p, *tag);
                let vals: Vec<Vec3> = sel.iter().map(|&i| particle_vector(v, field, i)).collect();
                match self.format {
                    Format::Sum => {
                        let t = vals.iter().fold(Vec3::zeros(), |a, b| a + b);
                        let _ = writeln!(s, "{}", vec6(&t));
                    }
                    Format::Max => {
                        // the vector with the largest norm, first in id order on ties
                        let mut best = Vec3::zeros();
                        let mut bn = -1.0;
                        for x in &vals {
                            if x.norm() > bn {
                                bn = x.norm();
                                best = *x;
                            }
                        }
                        let _ = writeln!(s, "{}", vec6(&best));
                    }
                    Format::RawSeries => {
                        for x in &vals {
                            let _ = write!(s, "{}  ", vec6(x));
                        }
                        let _ = writeln!(s);
                    }
                    Format::Raw2 | Format::RawWithId => {
                        for (&i, x) in sel.iter().zip(&vals) {
                            if self.format == Format::RawWithId {
                                let _ = write!(s, "{} ", v.p.id[i]);
                            }
                            let _ = writeln!(s, "{} {}", vec6(&v.p.pos[i]), vec6(x));
                        }
                    }
                    Format::Dx => {
                        dx_header(&mut s, sel.len(), field, "3-vector");
                        for (&i, x) in sel.iter().zip(&vals) {
                            let _ = writeln!(s, "{} {}", vec6(&v.p.pos[i]), vec6(x));
                        }
                    }
                    _ => unreachable!("checked by check_format"),
                }
            }
            Source::InteractionScalar { group, field, tag } => {
                let g = find_group(v, group)?;
                let mut contacts = g.stored_contacts();
                if let (Some((t, m)), Format::Sum | Format::Max | Format::Raw) = (tag, self.format)
                {
                    let hit = |i: u32| tag_matches(v.p.tag[i as usize], *t, *m);
                    contacts.retain(|c| hit(c.i) || hit(c.j));
                }
                let vals: Vec<f64> = contacts
                    .iter()
                    .map(|c| interaction_scalar(g, c, field))
                    .collect();
                match self.format {
                    Format::Sum => {
                        let _ = writeln!(s, "{}", fmt_e(vals.iter().fold(0.0, |a, b| a + b), 10));
                    }
                    Format::Max => {
                        let m = vals.iter().cloned().fold(f64::NEG_INFINITY, f64::max);
                        let _ = writeln!(s, "{}", g6(if vals.is_empty() { 0.0 } else { m }));
                    }
                    _ => {
                        for (c, x) in contacts.iter().zip(&vals) {
                            interaction_prefix(&mut s, v, c, self.format);
                            let _ = writeln!(s, "{}", g6(*x));
                        }
                    }
                }
            }
            Source::InteractionVector { group, field } => {
                let g = find_group(v, group)?;
                let contacts = g.stored_contacts();
                let vals: Vec<Vec3> = contacts
                    .iter()
                    .map(|c| interaction_vector(g, c, field))
                    .collect();
                match self.format {
                    Format::Sum => {
                        let t = vals.iter().fold(Vec3::zeros(), |a, b| a + b);
                        let _ = writeln!(s, "{}", vec6(&t));
                    }
                    _ => {
                        for (c, x) in contacts.iter().zip(&vals) {
                            interaction_prefix(&mut s, v, c, self.format);
                            let _ = writeln!(s, "{}", vec6(x));
                        }
                    }
                }
            }
            Source::Wall { walls, field } => {
                for name in walls {
                    let w = v.walls.iter().find(|w| &w.name == name).ok_or_else(|| {
                        Error::msg(format!(
                            "wall saver '{}': no wall named '{}'",
                            self.file_name, name
                        ))
                    })?;
                    let x = if field == "Force" { w.force } else { w.pos };
                    let _ = write!(
                        s,
                        "{} {} {}  ",
                        fmt_e(x.x, 10),
                        fmt_e(x.y, 10),
                        fmt_e(x.z, 10)
                    );
                }
                let _ = writeln!(s);
            }
        }
        Ok(s)
    }
}

fn vec6(x: &Vec3) -> String {
    format!("{} {} {}", g6(x.x), g6(x.y), g6(x.z))
}

fn selected(p: &Particles, tag: Option<(i64, i64)>) -> Vec<usize> {
    (0..p.len())
        .filter(|&i| tag.is_none_or(|(t, m)| tag_matches(p.tag[i], t, m)))
        .collect()
}

fn find_group<'a>(v: &'a View, name: &str) -> Result<&'a PairGroup> {
    v.pairs.iter().find(|g| g.name == name).ok_or_else(|| {
        Error::msg(format!(
            "interaction saver: no pair interaction group named '{name}'"
        ))
    })
}

fn dx_header(s: &mut String, n: usize, field: &str, structure: &str) {
    let _ = write!(
        s,
        "points = {n}\nformat = ascii\ndependency = positions, positions\ninterleaving = field\nfield = locations, {field}\nstructure = 3-vector, {structure}\ntype = float, float  \nheader =  marker \"Start\\n\"\n\nend\nStart\n"
    );
}

/// ESyS particle scalar fields (Model/RotParticle.cpp, Particle.cpp).
pub fn particle_scalar(v: &View, field: &str, i: usize) -> f64 {
    let p = v.p;
    let lin = 0.5 * p.mass[i] * p.vel[i].norm_squared();
    let rot = match v.thermal {
        // ESyS's RotThermalSphere and RotSphereVi save `e_kin` with the sphere's 0.4 m r^2
        // although they turn with 0.5 m r^2, and without the rotation at t = 0 (measured:
        // findings/thermal.md §1, the vi_friction case)
        Some(0) => 0.0,
        Some(_) => 0.5 * (0.4 * p.mass[i] * p.radius[i] * p.radius[i]) * p.angvel[i].norm_squared(),
        None if v.rotational => 0.5 * p.inertia[i] * p.angvel[i].norm_squared(),
        None => 0.0,
    };
    match field {
        "id" => p.id[i] as f64,
        "tag" => p.tag[i] as f64,
        "e_kin" => lin + rot,
        "e_kin_linear" => lin,
        "e_kin_rot" => rot,
        "radius" => p.radius[i],
        "v_abs" => p.vel[i].norm(),
        "mass" => p.mass[i],
        "temperature" => p.thermal[i].temperature,
        _ => 0.0,
    }
}

pub fn particle_vector(v: &View, field: &str, i: usize) -> Vec3 {
    let p = v.p;
    match field {
        "displacement" => p.pos[i] - p.init_pos[i],
        "velocity" => p.vel[i],
        // their angular velocity reads 0 at t = 0 (measured: findings/thermal.md §1, vi_friction)
        "ang_velocity" if v.thermal == Some(0) => Vec3::zeros(),
        "ang_velocity" => p.angvel[i],
        "position" => p.pos[i],
        "force" => p.force[i],
        "moment" => p.moment[i],
        _ => Vec3::zeros(),
    }
}

pub fn interaction_scalar(g: &PairGroup, c: &Contact, field: &str) -> f64 {
    match field {
        "potential_energy" => g.law.potential_energy(c),
        "count" => g.law.count(c),
        "slipping" => (c.touching && c.slipping) as i64 as f64,
        "sticking" => (c.touching && !c.slipping) as i64 as f64,
        "dissipated_energy" => c.e_diss,
        _ => 0.0,
    }
}

pub fn interaction_vector(g: &PairGroup, c: &Contact, field: &str) -> Vec3 {
    match field {
        "force" => g.law.force_field(c),
        // measured: ESyS saves the normal force on p2 but the tangential force on p1
        "normal_force" => -c.fn1,
        "tangential_force" | "frictional_force" => c.ft,
        _ => Vec3::zeros(),
    }
}

fn interaction_prefix(s: &mut String, v: &View, c: &Contact, f: Format) {
    let (i, j) = (c.i as usize, c.j as usize);
    let p = v.p;
    match f {
        Format::Raw => {
            let _ = write!(s, "{} ", vec6(&c.pos));
        }
        Format::Raw2 => {
            let _ = write!(
                s,
                "{} {} {} {} {} ",
                vec6(&p.pos[i]),
                g6(p.radius[i]),
                vec6(&p.pos[j]),
                g6(p.radius[j]),
                vec6(&c.pos)
            );
        }
        Format::RawWithId => {
            let _ = write!(s, "{} {} {} ", p.id[i], p.id[j], vec6(&c.pos));
        }
        Format::RawWithPosId => {
            let _ = write!(
                s,
                "{} {} {} {} {} ",
                p.id[i],
                p.id[j],
                vec6(&p.pos[i]),
                vec6(&p.pos[j]),
                vec6(&c.pos)
            );
        }
        _ => {}
    }
}
