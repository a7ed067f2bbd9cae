//! Body forces: ESyS `GravityPrms(name, acceleration)` (BodyForceGroup.hpp, dossier §4.8):
//! `F = m g` at the centre of every particle, non-dynamic ones included (they just do not move).

use crate::math::Vec3;
use crate::model::particles::Particles;
use rayon::prelude::*;

#[derive(Debug, Clone)]
pub struct Gravity {
    pub name: String,
    pub g: Vec3,
}

impl Gravity {
    pub fn apply(&self, p: &mut Particles) {
        p.force
            .par_iter_mut()
            .zip(&p.mass)
            .with_min_len(4096)
            .for_each(|(f, m)| *f += self.g * *m);
    }
}
