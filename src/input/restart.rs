//! Restart checkpoints (`RestartCheckPointPrms`), read back for `loadCheckPoint`: the header
//! `<prefix>_t=<t>_0.txt` and the data files it lists, as ESyS 2.3.5 and esys-rs write them
//! (dossier §6.2; reference_data/esys/findings/restart.md). Whitespace-separated tokens, read
//! like ESyS's C++ `>>`; every error names `file:line:col`.
//!
//! Header: `V 3`, numTimeSteps, dt, t, the version line (`ESyS-Particle_<v>_bzr_rev. [rev]`: the
//! Debian build writes no revision number and cannot read its own file; esys-rs accepts both),
//! `BoundingBox`, `PeriodicBoundaries`, `Dimension`, then the data file names. Data file: base
//! point, first cell index, N particle lines (RotSphere 32 tokens, NRotSphere 23), the bonded
//! groups, the dynamic groups (type, count, lines), `Walls n` (name, position, initial position,
//! normal), `Spheres 0`, `TriMesh 0`, `Mesh2D 0`.

use crate::error::{Error, Result, Source, Span};
use crate::math::{v3, Quat, Vec3};
use crate::model::particles::ParticleData;
use std::path::Path;
use std::sync::Arc;

/// One particle of a restart file, with the state `ParticleData` does not carry.
#[derive(Debug, Clone)]
pub struct RestartParticle {
    pub data: ParticleData,
    /// Position at the last neighbour rebuild ("old position").
    pub old_pos: Vec3,
    pub dynamic: bool,
    pub rotational: bool,
    /// RotSphere only: the file's moment of inertia, kept to the bit.
    pub inertia: Option<f64>,
}

/// One RotFriction interaction: `k r0 mu_d mu_s ks dt scaling meanR_scaling id1 id2 slipping
/// touching Ft`.
#[derive(Debug, Clone)]
pub struct RestartFriction {
    pub k: f64,
    pub ks: f64,
    pub id1: i64,
    pub id2: i64,
    pub slipping: bool,
    pub touching: bool,
    pub ft: Vec3,
}

#[derive(Debug, Clone)]
pub struct RestartWall {
    pub name: String,
    pub pos: Vec3,
    pub init_pos: Vec3,
    pub normal: Vec3,
}

#[derive(Debug, Clone)]
pub struct Restart {
    pub t: i64,
    pub bbox: (Vec3, Vec3),
    pub periodic: [bool; 3],
    pub particles: Vec<RestartParticle>,
    /// The RotFriction groups, in the file's order.
    pub friction: Vec<Vec<RestartFriction>>,
    pub walls: Vec<RestartWall>,
}

/// Most particles or interactions one file may announce (a corrupt count fails here, before any
/// allocation).
const MAX_COUNT: u64 = 100_000_000;

/// A token stream over one file, for messages with line and column.
struct Tokens {
    src: Arc<Source>,
    pos: usize,
}

impl Tokens {
    fn new(src: Arc<Source>) -> Tokens {
        Tokens { src, pos: 0 }
    }

    fn err_at(&self, start: usize, end: usize, msg: String) -> Error {
        Error::at(&Span::new(&self.src, start, end), msg)
    }

    /// The next token and where it starts and ends (empty at the end of the file).
    fn next(&mut self) -> (String, usize, usize) {
        let text = &self.src.text;
        let rest = &text[self.pos..];
        let skip = rest.len() - rest.trim_start().len();
        let start = self.pos + skip;
        let len = text[start..]
            .find(char::is_whitespace)
            .unwrap_or(text.len() - start);
        self.pos = start + len;
        (text[start..start + len].to_string(), start, start + len)
    }

    fn word(&mut self, want: &str) -> Result<()> {
        let (t, s, e) = self.next();
        if t != want {
            return Err(self.err_at(s, e, format!("expected '{want}', found '{t}'")));
        }
        Ok(())
    }

    fn f64(&mut self, what: &str) -> Result<f64> {
        let (t, s, e) = self.next();
        t.parse::<f64>()
            .ok()
            .filter(|x| x.is_finite())
            .ok_or_else(|| {
                self.err_at(
                    s,
                    e,
                    format!("expected {what} (a finite number), found '{t}'"),
                )
            })
    }

    fn i64(&mut self, what: &str) -> Result<i64> {
        let (t, s, e) = self.next();
        t.parse::<i64>()
            .map_err(|_| self.err_at(s, e, format!("expected {what} (an integer), found '{t}'")))
    }

    fn count(&mut self, what: &str) -> Result<usize> {
        let (t, s, e) = self.next();
        match t.parse::<u64>() {
            Ok(n) if n <= MAX_COUNT => Ok(n as usize),
            _ => Err(self.err_at(
                s,
                e,
                format!("expected {what} (a count from 0 to {MAX_COUNT}), found '{t}'"),
            )),
        }
    }

    fn flag(&mut self, what: &str) -> Result<bool> {
        Ok(self.i64(what)? != 0)
    }

    fn vec3(&mut self, what: &str) -> Result<Vec3> {
        Ok(v3(self.f64(what)?, self.f64(what)?, self.f64(what)?))
    }

    /// Skip the rest of the current line.
    fn skip_line(&mut self) {
        let rest = &self.src.text[self.pos..];
        self.pos += rest.find('\n').map_or(rest.len(), |k| k + 1);
    }
}

/// Read a restart checkpoint from its header file. `rotational`: the deck's particle type.
pub fn read_restart(header: &Path, rotational: bool) -> Result<Restart> {
    let mut h = Tokens::new(Source::read(header)?);
    h.word("V")?;
    let (v, s, e) = h.next();
    if v != "3" {
        return Err(h.err_at(s, e, format!("expected checkpoint version 3, found '{v}' (is this a RestartCheckPointPrms header, <prefix>_t=<t>_0.txt?)")));
    }
    h.i64("numTimeSteps")?;
    h.f64("the time step size")?;
    let t = h.i64("the time step")?;
    let (ver, s, e) = h.next();
    if !ver.starts_with("ESyS-Particle") {
        return Err(h.err_at(
            s,
            e,
            format!("expected the version line 'ESyS-Particle_..._bzr_rev.', found '{ver}'"),
        ));
    }
    // the revision number, present or not (the Debian build writes none)
    h.skip_line();
    h.word("BoundingBox")?;
    let bbox = (h.vec3("a corner")?, h.vec3("a corner")?);
    h.word("PeriodicBoundaries")?;
    let periodic = [h.flag("0 or 1")?, h.flag("0 or 1")?, h.flag("0 or 1")?];
    h.word("Dimension")?;
    let (dim, s, e) = h.next();
    if dim != "3D" {
        return Err(h.err_at(
            s,
            e,
            format!("only 3D checkpoints can be loaded by esys-rs yet, found '{dim}'"),
        ));
    }
    let dir = header.parent().unwrap_or(Path::new("."));
    let mut out = Restart {
        t,
        bbox,
        periodic,
        particles: Vec::new(),
        friction: Vec::new(),
        walls: Vec::new(),
    };
    loop {
        let (name, s, e) = h.next();
        if name.is_empty() {
            break;
        }
        if name.contains('/') || name == ".." {
            return Err(h.err_at(
                s,
                e,
                format!(
                    "a data file name must be a plain file name beside the header, found '{name}'"
                ),
            ));
        }
        read_data(&dir.join(&name), rotational, &mut out)?;
    }
    if out.particles.is_empty() && out.walls.is_empty() {
        return Err(Error::msg(format!(
            "{}: the header lists no data file",
            header.display()
        )));
    }
    Ok(out)
}

fn read_data(path: &Path, rotational: bool, out: &mut Restart) -> Result<()> {
    let mut d = Tokens::new(Source::read(path)?);
    d.vec3("the grid's base point")?;
    for _ in 0..3 {
        d.i64("the first cell index")?;
    }
    let n = d.count("the number of particles")?;
    for _ in 0..n {
        out.particles.push(particle(&mut d, rotational)?);
    }
    let (bonded, s, e) = d.next();
    if bonded != "0" {
        return Err(d.err_at(s, e, format!("this checkpoint has bonded interaction groups ({bonded}): bonds are not implemented in esys-rs yet")));
    }
    let groups = d.count("the number of dynamic interaction groups")?;
    for _ in 0..groups {
        let (kind, s, e) = d.next();
        if kind != "RotFriction" {
            return Err(d.err_at(s, e, format!("loading '{kind}' interactions is not implemented in esys-rs yet (only RotFriction)")));
        }
        let m = d.count("the number of interactions")?;
        let mut g = Vec::with_capacity(m.min(1 << 20));
        for _ in 0..m {
            g.push(friction(&mut d)?);
        }
        out.friction.push(g);
    }
    d.word("Walls")?;
    let nw = d.count("the number of walls")?;
    for _ in 0..nw {
        let (name, _, _) = d.next();
        out.walls.push(RestartWall {
            name,
            pos: d.vec3("a wall position")?,
            init_pos: d.vec3("a wall's initial position")?,
            normal: d.vec3("a wall normal")?,
        });
    }
    for block in ["Spheres", "TriMesh", "Mesh2D"] {
        d.word(block)?;
        let (k, s, e) = d.next();
        if k != "0" {
            return Err(d.err_at(
                s,
                e,
                format!("loading {block} from a checkpoint is not implemented in esys-rs yet"),
            ));
        }
    }
    Ok(())
}

/// `pos rad id tag mass initpos oldpos vel force circshift is_dynamic` (23 tokens), and for a
/// RotSphere `inertia quat(w x y z) angvel is_rotational` (32).
fn particle(d: &mut Tokens, rotational: bool) -> Result<RestartParticle> {
    let pos = d.vec3("a position")?;
    let radius = d.f64("a radius")?;
    let id = d.i64("an id")?;
    let tag = d.i64("a tag")?;
    let mass = d.f64("a mass")?;
    let init_pos = d.vec3("an initial position")?;
    let old_pos = d.vec3("an old position")?;
    let vel = d.vec3("a velocity")?;
    let force = d.vec3("a force")?;
    d.vec3("a circular shift")?;
    let dynamic = d.flag("the dynamic flag")?;
    let mut data = ParticleData::new(id, pos, radius, mass);
    data.tag = tag;
    data.init_pos = init_pos;
    data.vel = vel;
    data.force = force;
    let (mut inertia, mut rot) = (None, true);
    if rotational {
        inertia = Some(d.f64("a moment of inertia")?);
        let (w, x, y, z) = (d.f64("q0")?, d.f64("q1")?, d.f64("q2")?, d.f64("q3")?);
        data.quat = Quat::new(w, x, y, z);
        data.angvel = d.vec3("an angular velocity")?;
        rot = d.flag("the rotational flag")?;
    }
    Ok(RestartParticle {
        data,
        old_pos,
        dynamic,
        rotational: rot,
        inertia,
    })
}

fn friction(d: &mut Tokens) -> Result<RestartFriction> {
    let k = d.f64("k")?;
    d.f64("r0")?;
    d.f64("mu_d")?;
    d.f64("mu_s")?;
    let ks = d.f64("ks")?;
    d.f64("dt")?;
    d.i64("scaling")?;
    d.i64("meanR_scaling")?;
    Ok(RestartFriction {
        k,
        ks,
        id1: d.i64("id1")?,
        id2: d.i64("id2")?,
        slipping: d.flag("is_slipping")?,
        touching: d.flag("is_touching")?,
        ft: d.vec3("Ft")?,
    })
}
