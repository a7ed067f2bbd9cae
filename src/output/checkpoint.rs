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
use crate::error::{Error, Result};
use crate::model::domain::Domain;
use crate::model::particles::Particles;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

pub struct Checkpointer {
    pub prefix: String,
    pub begin: i64,
    pub end: i64,
    pub incr: i64,
}

impl Checkpointer {
    pub fn due(&self, t: i64) -> bool {
        t >= self.begin && t <= self.end && (t - self.begin) % self.incr.max(1) == 0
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
        let g = |x: f64| fmt_g(x, 6);
        let data_name = format!("{}_t={}_1.txt", base_name(&self.prefix), t);
        let mut h = String::new();
        let _ = write!(
            h,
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
        );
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
                let _ = write!(d, " {} {} {} {} {}", n9(q.w), n9(q.i), n9(q.j), n9(q.k), v9(&p.angvel[i]));
            }
            d.push('\n');
        }
        d.push_str("0\nTMIG 0\n");
        let hp = dir.join(format!("{}_t={}_0.txt", self.prefix, t));
        let dp = dir.join(format!("{}_t={}_1.txt", self.prefix, t));
        std::fs::write(&hp, h).map_err(|e| Error::io(&hp, &e))?;
        created.push(hp);
        std::fs::write(&dp, d).map_err(|e| Error::io(&dp, &e))?;
        created.push(dp);
        Ok(())
    }
}

/// The file name part of a prefix (ESyS lists data files relative to the header's folder).
fn base_name(prefix: &str) -> String {
    Path::new(prefix).file_name().map(|s| s.to_string_lossy().into_owned()).unwrap_or_else(|| prefix.to_string())
}
