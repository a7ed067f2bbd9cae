//! Interactions of particles that left the domain. ESyS drops a particle whose centre leaves
//! the domain (its table, widened to whole cells) from its listings and savers at a rebuild, but
//! keeps it in the neighbour table while it is within one cell beyond the face: it goes on
//! moving, keeps its interactions, meets new neighbours, and is listed again if it comes back;
//! beyond that layer it is deleted (measured: reference_data/esys/findings/lost_contacts/;
//! reference cases lost_contact, lost_meets, lost_return). esys-rs keeps such particles apart
//! (unlisted) and their interactions here: at each rebuild every pair of a particle that left
//! with any particle within `r1 + r2 + skin` that the group's tags accept, a pair that touched
//! keeping its history (the survival rule of [`super::PairGroup::rebuild`]); the particles are
//! found by id, in the domain or not.

use super::{eval_pair, Contact, Law, Motion};
use crate::math::Vec3;
use crate::model::particles::Particles;

/// One interaction of a pair group with at least one particle that left the domain.
#[derive(Debug, Clone)]
pub struct LostPair {
    /// The pair group it belongs to (its index).
    pub group: usize,
    /// Ids of the interaction's p1 and p2.
    pub ids: [i64; 2],
    pub c: Contact,
}

/// Where a particle of a lost pair is: in the domain (index into the particles) or lost.
#[derive(Clone, Copy)]
pub enum Place {
    Inside(usize),
    Lost(usize),
}

/// A particle's position, radius, velocity, spin and inverse mass, in the domain or lost.
fn at(place: Place, inside: &Particles, lost: &Particles) -> (Vec3, f64, Vec3, Vec3, f64) {
    let (p, i) = match place {
        Place::Inside(i) => (inside, i),
        Place::Lost(i) => (lost, i),
    };
    let im = if p.dynamic[i] { 1.0 / p.mass[i] } else { 0.0 };
    (p.pos[i], p.radius[i], p.vel[i], p.angvel[i], im)
}

/// Evaluate one lost pair on the current state (the same apart test and law as the group's own
/// contacts, [`super::eval_pair`]). Returns whether it touches, so that its forces apply.
pub fn eval(
    law: &Law,
    lp: &mut LostPair,
    a: Place,
    b: Place,
    ps: [&Particles; 2],
    dt: f64,
) -> bool {
    let (x1, r1, v1, w1, im1) = at(a, ps[0], ps[1]);
    let (x2, r2, v2, w2, im2) = at(b, ps[0], ps[1]);
    let load = |mass: bool| Motion {
        v: [v1, v2],
        w: [w1, w2],
        im: if mass { [im1, im2] } else { [0.0; 2] },
    };
    eval_pair(law, &mut lp.c, [x1, x2], [r1, r2], load, dt);
    lp.c.touching
}
