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

use super::{Contact, Law, PairKin};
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

fn at(place: Place, inside: &Particles, lost: &Particles) -> (Vec3, Vec3, Vec3, f64, f64) {
    let (p, i) = match place {
        Place::Inside(i) => (inside, i),
        Place::Lost(i) => (lost, i),
    };
    let im = if p.dynamic[i] { 1.0 / p.mass[i] } else { 0.0 };
    (p.pos[i], p.vel[i], p.angvel[i], p.radius[i], im)
}

/// Evaluate one lost pair on the current state (the same apart test and law as the group's own
/// contacts). Returns whether it touches, so that its forces apply.
pub fn eval(
    law: &Law,
    lp: &mut LostPair,
    a: Place,
    b: Place,
    ps: [&Particles; 2],
    dt: f64,
) -> bool {
    let (x1, v1, w1, r1, im1) = at(a, ps[0], ps[1]);
    let (x2, v2, w2, r2, im2) = at(b, ps[0], ps[1]);
    let r0 = r1 + r2;
    if (x1 - x2).norm_squared() >= r0 * r0 && !law.reaches_apart() {
        lp.c.part(law.keeps_last_force());
        return false;
    }
    let (im1, im2) = if law.needs_mass() {
        (im1, im2)
    } else {
        (0.0, 0.0)
    };
    let kin = PairKin {
        x1,
        x2,
        v1,
        v2,
        w1,
        w2,
        r1,
        r2,
        im1,
        im2,
    };
    law.eval(&mut lp.c, &kin, dt);
    lp.c.touching
}
