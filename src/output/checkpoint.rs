//! ESyS snapshot checkpoints (`CheckPointPrms`, Parallel/CheckPointInfo.cpp and
//! Model/RotParticle.cpp `saveSnapShotData`; dossier §6.2), the input of Debian's `dump2vtk`.
//!
//! `<prefix>_t=<t>_0.txt` is the header: `V 3`, numTimeSteps, dt, t, a version line, the geometry
//! lines, then the data file names. The installed ESyS writes its version line with no number after
//! `_bzr_rev.`, which its own `dump2vtk` then misreads as "0 files" and converts to an empty .vtu
//! (measured); we write `_bzr_rev. 0` so the series converts as is. `<prefix>_t=<t>_1.txt` holds N,
//! then one line per particle, 9 significant digits: RotSphere = `pos rad id tag mass
//! initpos oldpos vel force circular_shift quat(w x y z) angvel` (29 tokens), NRotSphere the first
//! 22; then the bonded-group count and `TMIG 0`.

use super::fmt::fmt_g;
use crate::error::Result;
use crate::model::domain::Domain;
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
        self.when.due(t)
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
                "{} {} {} {} {} {} {} {} {} 0 0 0",
                v9(&p.pos[i]),
                n9(p.radius[i]),
                p.id[i],
                p.tag[i],
                n9(p.mass[i]),
                v9(&p.init_pos[i]),
                v9(&p.rebuild_pos[i]),
                v9(&p.vel[i]),
                v9(&p.force[i])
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
        d.push_str("0\nTMIG 0\n");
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

/// The file name part of a prefix (ESyS lists data files relative to the header's folder).
fn base_name(prefix: &str) -> String {
    Path::new(prefix)
        .file_name()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_else(|| prefix.to_string())
}

/// ESyS restart checkpoints (`RestartCheckPointPrms`; SubLattice.hpp `saveCheckPointData`, dossier
/// §6.2): the same header as a snapshot, and a data file with the neighbour-table base point, the
/// first cell index, N, the 32-token particle lines (`pos rad id tag mass initpos oldpos vel force
/// circular_shift is_dynamic inertia quat angvel is_rotational`), the bonded groups (none here),
/// the RotFriction groups' interaction lines (`k r0 mu_d mu_s ks dt scaling meanR_scaling id1 id2
/// is_slipping is_touching Ft`), and the walls, all at `Precision` significant digits. With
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
    pub pairs: &'a [crate::interactions::PairGroup],
    pub walls: &'a [crate::model::walls::Wall],
}

impl RestartCheckpointer {
    pub fn due(&self, t: i64) -> bool {
        self.when.due(t)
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
            let q = &p.quat[i];
            let _ = writeln!(
                d,
                "{} {} {} {} {} {} {} {} {} 0 0 0 {} {} {} {} {} {} {} {}",
                v3(&p.pos[i]),
                n(p.radius[i]),
                p.id[i],
                p.tag[i],
                n(p.mass[i]),
                v3(&p.init_pos[i]),
                v3(&p.rebuild_pos[i]),
                v3(&p.vel[i]),
                v3(&p.force[i]),
                p.dynamic[i] as i32,
                n(p.inertia[i]),
                n(q.w),
                n(q.i),
                n(q.j),
                n(q.k),
                v3(&p.angvel[i]),
                p.rotational[i] as i32
            );
        }
        d.push_str("0\n");
        let fric: Vec<_> = v
            .pairs
            .iter()
            .filter_map(|g| match &g.law {
                crate::interactions::Law::RotFriction(l) => Some((g, l)),
                _ => None,
            })
            .collect();
        let _ = writeln!(d, "{}", fric.len());
        for (g, l) in fric {
            let _ = writeln!(d, "RotFriction\n{}", g.contacts.len());
            // in storage order, as ESyS lists them: a checkpoint loaded back keeps that order
            for c in g.stored_contacts() {
                let (i, j) = (c.i as usize, c.j as usize);
                let _ = writeln!(
                    d,
                    "{} {} {} {} {} {} {} {} {} {} {} {} {}",
                    n(c.k),
                    n(p.radius[i] + p.radius[j]),
                    n(l.dynamic_mu),
                    n(l.static_mu),
                    n(c.ks),
                    n(v.dt),
                    l.scaling as i32,
                    l.mean_r_scaling as i32,
                    p.id[i],
                    p.id[j],
                    (c.touching && c.slipping) as i32,
                    c.touching as i32,
                    v3(&c.ft)
                );
            }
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
        d.push_str("Spheres 0\nTriMesh 0\nMesh2D 0\n");
        write_pair(dir, &self.prefix, v.t, &header, &d, created)
    }
}
