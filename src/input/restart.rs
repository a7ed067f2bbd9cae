//! Restart checkpoints (`RestartCheckPointPrms`), read back for `loadCheckPoint`: the header
//! `<prefix>_t=<t>_0.txt` and the data files it lists, as ESyS 2.3.5 and esys-rs write them
//! (dossier §6.2; reference_data/esys/findings/restart.md). Whitespace-separated tokens, read
//! like ESyS's C++ `>>`; every error names `file:line:col`.
//!
//! Header: `V 3`, numTimeSteps, dt, t, the version line (`ESyS-Particle_<v>_bzr_rev. [rev]`: the
//! Debian build writes no revision number and cannot read its own file; esys-rs accepts both),
//! `BoundingBox`, `PeriodicBoundaries`, `Dimension`, then the data file names. Data file: base
//! point, first cell index, N particle lines (RotSphere 32 tokens, NRotSphere 23), the bonded
//! groups, the dynamic groups (type `RotFriction` or `Friction`, count, lines), `Walls n` (name,
//! position, initial position, normal), `Spheres n` (name, position, initial position, radius),
//! `TriMesh n` (name, `3D-Nodes`, `Tri3`), `Mesh2D n` (name, `2D-Nodes`, `Line2`).

use super::mesh::{LineMeshData, MeshData};
use super::tokens::Tokens;
use crate::error::{Error, Result, Source};
use crate::math::{Quat, Vec3};
use crate::model::particles::ParticleData;
use std::path::Path;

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

/// One frictional interaction: RotFriction `k r0 mu_d mu_s ks dt scaling meanR_scaling id1 id2
/// slipping touching Ft`, Friction (NRotFriction, VWFriction) `k r0 mu ks dt scaling id1 id2
/// slipping touching Ft`.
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

/// A sphere body: name, position, initial position, radius.
#[derive(Debug, Clone)]
pub struct RestartBody {
    pub name: String,
    pub pos: Vec3,
    pub init_pos: Vec3,
    pub radius: f64,
}

/// One saved interaction group: its block name (`RotFriction`, `Friction`) and interactions.
#[derive(Debug, Clone)]
pub struct SavedGroup {
    pub kind: String,
    pub lines: Vec<RestartFriction>,
}

#[derive(Debug, Clone)]
pub struct Restart {
    pub t: i64,
    pub bbox: (Vec3, Vec3),
    pub periodic: [bool; 3],
    pub particles: Vec<RestartParticle>,
    /// The saved interaction groups, in the file's order.
    pub groups: Vec<SavedGroup>,
    pub walls: Vec<RestartWall>,
    pub bodies: Vec<RestartBody>,
    /// Triangle meshes: name, nodes and triangles.
    pub meshes: Vec<(String, MeshData)>,
    pub line_meshes: Vec<(String, LineMeshData)>,
}

/// Read a restart checkpoint from its header file. `rotational`: the deck's particle type.
pub fn read_restart(header: &Path, rotational: bool) -> Result<Restart> {
    let mut h = Tokens::new(Source::read(header)?);
    h.word("V")?;
    let (v, s, e) = h.token();
    if v != "3" {
        return Err(h.err_at(s, e, format!("expected checkpoint version 3, found '{v}' (is this a RestartCheckPointPrms header, <prefix>_t=<t>_0.txt?)")));
    }
    h.i64("numTimeSteps")?;
    h.f64("the time step size")?;
    let t = h.i64("the time step")?;
    let (ver, s, e) = h.token();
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
    let (dim, s, e) = h.token();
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
        groups: Vec::new(),
        walls: Vec::new(),
        bodies: Vec::new(),
        meshes: Vec::new(),
        line_meshes: Vec::new(),
    };
    loop {
        let (name, s, e) = h.token();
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
    let (bonded, s, e) = d.token();
    if bonded != "0" {
        return Err(d.err_at(s, e, format!("this checkpoint has bonded interaction groups ({bonded}): bonds are not implemented in esys-rs yet")));
    }
    let groups = d.count("the number of dynamic interaction groups")?;
    for _ in 0..groups {
        let (kind, s, e) = d.token();
        let rot = match kind.as_str() {
            "RotFriction" => true,
            "Friction" => false,
            _ => return Err(d.err_at(s, e, format!("loading '{kind}' interactions is not implemented in esys-rs yet (only RotFriction and Friction)"))),
        };
        let m = d.count("the number of interactions")?;
        let mut lines = Vec::with_capacity(m.min(1 << 20));
        for _ in 0..m {
            lines.push(friction(&mut d, rot)?);
        }
        out.groups.push(SavedGroup { kind, lines });
    }
    out.walls = named(&mut d, "Walls", "walls", |d, name| {
        Ok(RestartWall {
            name,
            pos: d.vec3("a wall position")?,
            init_pos: d.vec3("a wall's initial position")?,
            normal: d.vec3("a wall normal")?,
        })
    })?;
    out.bodies = named(&mut d, "Spheres", "sphere bodies", |d, name| {
        Ok(RestartBody {
            name,
            pos: d.vec3("a sphere body's position")?,
            init_pos: d.vec3("a sphere body's initial position")?,
            radius: d.f64("a sphere body's radius")?,
        })
    })?;
    out.meshes = named(&mut d, "TriMesh", "triangle meshes", |d, name| {
        d.word("3D-Nodes")?;
        Ok((name, super::mesh::tri_mesh(d, None)?))
    })?;
    out.line_meshes = named(&mut d, "Mesh2D", "2D meshes", |d, name| {
        d.word("2D-Nodes")?;
        Ok((name, super::mesh::line_mesh(d, None)?))
    })?;
    Ok(())
}

/// A section `WORD n` and its n items, each a name and what `item` reads after it.
fn named<T>(
    d: &mut Tokens,
    word: &str,
    what: &str,
    item: impl Fn(&mut Tokens, String) -> Result<T>,
) -> Result<Vec<T>> {
    d.word(word)?;
    let n = d.count(&format!("the number of {what}"))?;
    let mut v = Vec::with_capacity(n.min(1 << 16));
    for _ in 0..n {
        let (name, _, _) = d.token();
        v.push(item(d, name)?);
    }
    Ok(v)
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
    let shift = d.vec3("a circular shift")?;
    let dynamic = d.flag("the dynamic flag")?;
    let mut data = ParticleData::new(id, pos, radius, mass);
    data.tag = tag;
    // the file's initial position is before the periodic wraps, which the shift holds
    data.init_pos = init_pos + shift;
    data.circ_shift = shift;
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

fn friction(d: &mut Tokens, rot: bool) -> Result<RestartFriction> {
    let k = d.f64("k")?;
    d.f64("r0")?;
    d.f64("mu_d")?;
    if rot {
        d.f64("mu_s")?;
    }
    let ks = d.f64("ks")?;
    d.f64("dt")?;
    d.i64("scaling")?;
    if rot {
        d.i64("meanR_scaling")?;
    }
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
