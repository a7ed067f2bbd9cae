//! Body forces: ESyS `GravityPrms(name, acceleration)` (BodyForceGroup.hpp, dossier §4.8):
//! `F = m g` at the centre of every particle, non-dynamic ones included (they just do not move);
//! and `BuoyancyPrms(name, acceleration, fluidDensity, fluidHeight)`: Archimedes' force
//! `F = (-g rho) V` on the submerged volume V of each sphere below the free surface at height
//! `fluidHeight` along `-g` (a spherical cap `pi h^2 (3R - h)/3` of depth h when the surface cuts
//! it), no moment, no drag (measured: reference_data/esys/findings/laws_extra.md §2; exact
//! wherever the centre is not below the surface, within 3 ulp where it is).

use crate::math::Vec3;
use crate::model::particles::Particles;
use rayon::prelude::*;

#[derive(Debug, Clone)]
pub struct Gravity {
    pub name: String,
    pub g: Vec3,
    /// A buoyancy group: the fluid's density and the height of its surface.
    pub fluid: Option<(f64, f64)>,
}

/// The volume of a sphere of radius `r` below a surface `d` below its centre (`d` < 0: the
/// centre is submerged), ESyS's groupings.
fn submerged(r: f64, d: f64) -> f64 {
    if d >= r {
        0.0
    } else if d <= -r {
        4.0 * std::f64::consts::PI * r * r * r / 3.0
    } else {
        let h = r - d;
        std::f64::consts::PI * h * h * (3.0 * r - h) / 3.0
    }
}

impl Gravity {
    pub fn apply(&self, p: &mut Particles) {
        let Some((rho, height)) = self.fluid else {
            p.force
                .par_iter_mut()
                .zip(&p.mass)
                .with_min_len(4096)
                .for_each(|(f, m)| *f += self.g * *m);
            return;
        };
        let up = -self.g / self.g.norm();
        let lift = -self.g * rho;
        let (pos, radius) = (&p.pos, &p.radius);
        p.force
            .par_iter_mut()
            .enumerate()
            .with_min_len(4096)
            .for_each(|(i, f)| {
                let v = submerged(radius[i], pos[i].dot(&up) - height);
                if v != 0.0 {
                    *f += lift * v;
                }
            });
    }
}
