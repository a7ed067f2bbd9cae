//! ESyS snapshot checkpoints (`CheckPointPrms`, Parallel/CheckPointInfo.cpp and
//! Model/RotParticle.cpp `saveSnapShotData`; dossier §6.2), the input of Debian's `dump2vtk`.
//!
//! `<prefix>_t=<t>_0.txt` is the header: `V 3`, numTimeSteps, dt, t, a version line, the geometry
//! lines, then the data file names. The installed ESyS writes its version line with no number after
//! `_bzr_rev.`, which its own `dump2vtk` then misreads as "0 files" and converts to an empty .vtu
//! (measured); we write `_bzr_rev. 0` so the series converts as is. `<prefix>_t=<t>_1.txt` holds N,
//! then one line per particle, 9 significant digits: RotSphere = `pos rad id tag mass
//! initpos oldpos vel force circular_shift quat(w x y z) angvel` (29 tokens), NRotSphere the first
//! 22; then the bonded-group count and `TMIG n` with the triangle meshes (ESyS lists no 2D
//! line mesh there: measured, reference_data/esys/findings/restart.md §7).

use super::fmt::fmt_g;
use crate::error::Result;
use crate::interactions::line_mesh::LineMesh;
use crate::interactions::{Law, PairGroup};
use crate::model::bodies::SphereBody;
use crate::model::domain::Domain;
use crate::model::mesh::Mesh;
use crate::model::particles::Particles;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

pub struct Checkpointer {
    pub prefix: String,
    pub when: super::Schedule,
}

impl Checkpointer {
    /// The `<prefix>_t=<t>_0.txt` header text.
    pub fn header(&self, t: i64, num_steps: i64, dt: f64, domain: &Domain) -> String {
        let g = |x: f64| fmt_g(x, 6);
        let data_name = format!("{}_t={}_1.txt", base_name(&self.prefix), t);
        format!(
            "V 3\n{}\n{}\n{}\nESyS-Particle_2.3.4_bzr_rev. 0\nBoundingBox {} {} {} {} {} {}\nPeriodicBoundaries {} {} {}\nDimension 3D\n{}",
            num_steps,
            g(dt),
            t,
            g(domain.min.x),
            g(domain.min.y),
            g(domain.min.z),
            g(domain.max.x),
            g(domain.max.y),
            g(domain.max.z),
            domain.periodic[0] as i32,
            domain.periodic[1] as i32,
            domain.periodic[2] as i32,
            data_name
        )
    }

    pub fn due(&self, t: i64) -> bool {
        self.when.due_or_end(t)
    }

    #[allow(clippy::too_many_arguments)]
    pub fn write(
        &self,
        dir: &Path,
        t: i64,
        num_steps: i64,
        dt: f64,
        domain: &Domain,
        p: &Particles,
        rotational: bool,
        meshes: &[Mesh],
        created: &mut Vec<PathBuf>,
    ) -> Result<()> {
        let h = self.header(t, num_steps, dt, domain);
        let n9 = |x: f64| fmt_g(x, 9);
        let v9 = |v: &crate::math::Vec3| format!("{} {} {}", n9(v.x), n9(v.y), n9(v.z));
        let mut d = String::with_capacity(p.len() * 300);
        let _ = writeln!(d, "{}", p.len());
        for i in 0..p.len() {
            let _ = write!(
                d,
                "{} {} {} {} {} {} {} {} {} {}",
                v9(&p.pos[i]),
                n9(p.radius[i]),
                p.id[i],
                p.tag[i],
                n9(p.mass[i]),
                v9(&(p.init_pos[i] - p.circ_shift[i])),
                v9(&p.rebuild_pos[i]),
                v9(&p.vel[i]),
                v9(&p.force[i]),
                v9(&p.circ_shift[i])
            );
            if rotational {
                let q = &p.quat[i];
                let _ = write!(
                    d,
                    " {} {} {} {} {}",
                    n9(q.w),
                    n9(q.i),
                    n9(q.j),
                    n9(q.k),
                    v9(&p.angvel[i])
                );
            }
            d.push('\n');
        }
        let _ = writeln!(d, "0\nTMIG {}", meshes.len());
        for m in meshes {
            tri_mesh(&mut d, m, &n9);
        }
        write_pair(dir, &self.prefix, t, &h, &d, created)
    }
}

/// Writes a checkpoint's header `<prefix>_t=<t>_0.txt` and data file `<prefix>_t=<t>_1.txt`
/// (ESyS: one data file per worker; esys-rs is one worker).
fn write_pair(
    dir: &Path,
    prefix: &str,
    t: i64,
    header: &str,
    data: &str,
    created: &mut Vec<PathBuf>,
) -> Result<()> {
    for (k, text) in [(0, header), (1, data)] {
        let path = dir.join(format!("{prefix}_t={t}_{k}.txt"));
        super::write_whole(&path, text.as_bytes(), created)?;
    }
    Ok(())
}

/// A triangle mesh as ESyS's checkpoints list it (measured: reference_data/esys/findings/
/// restart.md §7): its name; `3D-Nodes N` and the nodes its triangles use, sorted by id, as
/// `id id 0 x y z` (the id twice, tag 0, whatever the mesh file said); `Tri3 M` and the
/// triangles, `id tag node0 node1 node2`, in the mesh's order.
fn tri_mesh(d: &mut String, m: &Mesh, n: &dyn Fn(f64) -> String) {
    let mut used: Vec<usize> = m.tris.iter().flat_map(|t| t.nodes).collect();
    used.sort_by_key(|&k| m.node_ids[k]);
    used.dedup();
    let _ = writeln!(d, "{}\n3D-Nodes {}", m.name, used.len());
    for k in used {
        let (id, x) = (m.node_ids[k], m.nodes[k]);
        let _ = writeln!(d, "{id} {id} 0 {} {} {}", n(x.x), n(x.y), n(x.z));
    }
    let _ = writeln!(d, "Tri3 {}", m.tris.len());
    for t in &m.tris {
        let [a, b, c] = t.nodes.map(|k| m.node_ids[k]);
        let _ = writeln!(d, "{} {} {a} {b} {c}", t.id, t.tag);
    }
}

/// A 2D line mesh in a restart checkpoint, the triangle mesh's layout in 2D (measured):
/// `2D-Nodes N` with `id id 0 x y`, `Line2 M` with `id tag node0 node1`.
fn line_mesh(d: &mut String, m: &LineMesh, n: &dyn Fn(f64) -> String) {
    let mut used: Vec<usize> = m.edges.iter().flat_map(|&(_, a, b)| [a, b]).collect();
    used.sort_by_key(|&k| m.nodes[k].0);
    used.dedup();
    let _ = writeln!(d, "{}\n2D-Nodes {}", m.name, used.len());
    for k in used {
        let (id, x) = m.nodes[k];
        let _ = writeln!(d, "{id} {id} 0 {} {}", n(x.x), n(x.y));
    }
    let _ = writeln!(d, "Line2 {}", m.edges.len());
    for &(id, a, b) in &m.edges {
        let _ = writeln!(d, "{id} {} {} {}", m.tag, m.nodes[a].0, m.nodes[b].0);
    }
}

/// The name under which ESyS writes a group's interactions into a restart checkpoint, for the
/// laws whose interactions carry state ESyS saves (measured: RotFriction, and NRotFriction and
/// VWFriction both as `Friction`); the elastic laws and the dashpot write nothing.
pub fn saved_block(law: &Law) -> Option<&'static str> {
    match law {
        Law::RotFriction(_) => Some("RotFriction"),
        Law::NRotFriction(_) | Law::VWFriction(_) => Some("Friction"),
        _ => None,
    }
}

/// Why esys-rs cannot write a restart checkpoint of this law's interactions (their state in
/// ESyS's format is not measured), or none.
pub fn unsaved_state(law: &Law) -> Option<&'static str> {
    match law {
        Law::RollingFriction(_) => Some(
            "RollingFriction (an esys-rs extension: ESyS has no format for its rolling spring)",
        ),
        Law::Thermal(_) => {
            Some("RotThermalFriction or RotThermalElastic (ESyS's RotThermFriction lines)")
        }
        _ => None,
    }
}

/// One group's interaction lines, in storage order (a checkpoint loaded back keeps it):
/// RotFriction `k r0 mu_d mu_s ks dt scaling meanR_scaling id1 id2 is_slipping is_touching Ft`,
/// Friction `k r0 mu ks dt scaling id1 id2 is_slipping is_touching Ft` (measured; VWFriction
/// writes dt 0 and scaling 1, and its unused shear spring scaled as k is).
fn interactions(d: &mut String, g: &PairGroup, p: &Particles, dt: f64, n: &dyn Fn(f64) -> String) {
    let v3 = |a: &crate::math::Vec3| format!("{} {} {}", n(a.x), n(a.y), n(a.z));
    for c in g.stored_contacts() {
        let (i, j) = (c.i as usize, c.j as usize);
        let r0 = p.radius[i] + p.radius[j];
        let ids = format!("{} {}", p.id[i], p.id[j]);
        let flags = format!(
            "{} {}",
            (c.touching && c.slipping) as i32,
            c.touching as i32
        );
        let _ = match &g.law {
            Law::RotFriction(l) => writeln!(
                d,
                "{} {} {} {} {} {} {} {} {ids} {flags} {}",
                n(c.k),
                n(r0),
                n(l.dynamic_mu),
                n(l.static_mu),
                n(c.ks),
                n(dt),
                l.scaling as i32,
                l.mean_r_scaling as i32,
                v3(&c.ft)
            ),
            Law::NRotFriction(l) => writeln!(
                d,
                "{} {} {} {} {} {} {ids} {flags} {}",
                n(c.k),
                n(r0),
                n(l.mu),
                n(c.ks),
                n(dt),
                l.scaling as i32,
                v3(&c.ft)
            ),
            Law::VWFriction(l) => writeln!(
                d,
                "{} {} {} {} 0 1 {ids} {flags} {}",
                n(c.k),
                n(r0),
                n(l.static_mu),
                n(l.shear_k * (0.5 * r0)),
                v3(&c.ft)
            ),
            _ => Ok(()),
        };
    }
}

/// The file name part of a prefix (ESyS lists data files relative to the header's folder).
fn base_name(prefix: &str) -> String {
    Path::new(prefix)
        .file_name()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_else(|| prefix.to_string())
}

/// ESyS restart checkpoints (`RestartCheckPointPrms`; SubLattice.hpp `saveCheckPointData`, dossier
/// §6.2): the same header as a snapshot, and a data file with the neighbour-table base point, the
/// first cell index, N, the particle lines (`pos rad id tag mass initpos oldpos vel force
/// circular_shift is_dynamic`, 23 tokens, and for RotSpheres `inertia quat angvel is_rotational`,
/// 32), the bonded groups (none here), the groups with saved state ([`saved_block`]), the walls,
/// the sphere bodies, the triangle meshes and the 2D line meshes (measured:
/// reference_data/esys/findings/restart.md §7), all at `Precision` significant digits. With
/// `Precision=17` it is a bit-exact dump of the state, which is how esys-rs's arithmetic was
/// checked against ESyS's step by step.
pub struct RestartCheckpointer {
    pub prefix: String,
    pub when: super::Schedule,
    pub precision: usize,
}

pub struct RestartView<'a> {
    pub num_steps: i64,
    pub dt: f64,
    pub t: i64,
    pub domain: &'a Domain,
    pub grid_spacing: f64,
    pub p: &'a Particles,
    /// RotSphere lines (32 tokens) or NRotSphere ones (23).
    pub rotational: bool,
    pub pairs: &'a [PairGroup],
    pub walls: &'a [crate::model::walls::Wall],
    pub bodies: &'a [SphereBody],
    pub meshes: &'a [Mesh],
    pub line_meshes: &'a [LineMesh],
}

impl RestartCheckpointer {
    pub fn due(&self, t: i64) -> bool {
        self.when.due_or_end(t)
    }

    pub fn write(&self, dir: &Path, v: &RestartView, created: &mut Vec<PathBuf>) -> Result<()> {
        let n = |x: f64| fmt_g(x, self.precision);
        let v3 = |a: &crate::math::Vec3| format!("{} {} {}", n(a.x), n(a.y), n(a.z));
        let snap = Checkpointer {
            prefix: self.prefix.clone(),
            when: self.when,
        };
        let header = snap.header(v.t, v.num_steps, v.dt, v.domain);
        let mut d = String::new();
        // base point: the domain padded symmetrically to whole cells (dossier §5.3)
        let mut base = v.domain.min;
        for k in 0..3 {
            let l = v.domain.max[k] - v.domain.min[k];
            if !v.domain.periodic[k] && v.grid_spacing > 0.0 {
                let cells = (l / v.grid_spacing).ceil();
                base[k] -= 0.5 * (cells * v.grid_spacing - l);
            }
        }
        let _ = writeln!(d, "{}\n-1 -1 -1\n{}", v3(&base), v.p.len());
        let p = v.p;
        for i in 0..p.len() {
            let _ = write!(
                d,
                "{} {} {} {} {} {} {} {} {} {} {}",
                v3(&p.pos[i]),
                n(p.radius[i]),
                p.id[i],
                p.tag[i],
                n(p.mass[i]),
                v3(&(p.init_pos[i] - p.circ_shift[i])),
                v3(&p.rebuild_pos[i]),
                v3(&p.vel[i]),
                v3(&p.force[i]),
                v3(&p.circ_shift[i]),
                p.dynamic[i] as i32,
            );
            if v.rotational {
                let q = &p.quat[i];
                let _ = write!(
                    d,
                    " {} {} {} {} {} {} {}",
                    n(p.inertia[i]),
                    n(q.w),
                    n(q.i),
                    n(q.j),
                    n(q.k),
                    v3(&p.angvel[i]),
                    p.rotational[i] as i32
                );
            }
            d.push('\n');
        }
        // no bonded groups; then the groups whose interactions carry state, in creation order
        let saved: Vec<_> = v
            .pairs
            .iter()
            .filter_map(|g| saved_block(&g.law).map(|b| (g, b)))
            .collect();
        let _ = writeln!(d, "0\n{}", saved.len());
        for (g, block) in saved {
            let _ = writeln!(d, "{block}\n{}", g.contacts.len());
            interactions(&mut d, g, p, v.dt, &n);
        }
        let _ = writeln!(d, "Walls {}", v.walls.len());
        // sorted by name, as ESyS lists them
        let mut walls: Vec<_> = v.walls.iter().collect();
        walls.sort_by(|a, b| a.name.cmp(&b.name));
        for w in walls {
            let _ = writeln!(
                d,
                "{}\n{} {} {}",
                w.name,
                v3(&w.pos),
                v3(&w.init_pos),
                v3(&w.normal)
            );
        }
        // sphere bodies: name, then position, initial position and radius (measured)
        let _ = writeln!(d, "Spheres {}", v.bodies.len());
        for b in v.bodies {
            let _ = writeln!(
                d,
                "{}\n{} {} {}",
                b.name,
                v3(&b.pos),
                v3(&b.init_pos),
                n(b.radius)
            );
        }
        let _ = writeln!(d, "TriMesh {}", v.meshes.len());
        for m in v.meshes {
            tri_mesh(&mut d, m, &n);
        }
        let _ = writeln!(d, "Mesh2D {}", v.line_meshes.len());
        for m in v.line_meshes {
            line_mesh(&mut d, m, &n);
        }
        write_pair(dir, &self.prefix, v.t, &header, &d, created)
    }
}
