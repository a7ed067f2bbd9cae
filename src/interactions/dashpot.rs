//! Pair dashpot: ESyS `LinearDashpotPrms(name, damp, cutoff)` (Model/LinearDashpotInteraction.cpp,
//! dossier §4.6). Active while `|D| < cutoff (R1+R2)`: `F = damp A (v1 - v2)/|D|` with
//! `A = pi rbar^2` (rbar the mean radius), added to p2 and subtracted from p1, at the centres; it acts
//! on the full relative velocity, normal and tangential.

use super::{Contact, PairKin, PairLaw};

#[derive(Debug, Clone)]
pub struct LinearDashpot {
    pub damp: f64,
    pub cutoff: f64,
}

impl PairLaw for LinearDashpot {
    fn stiffness(&self, _r1: f64, _r2: f64) -> (f64, f64) {
        (0.0, 0.0)
    }
    fn eval(&self, c: &mut Contact, k: &PairKin, dt: f64) {
        let d = k.x1 - k.x2;
        let dist = d.norm();
        let r0 = k.r1 + k.r2;
        if dist < self.cutoff * r0 && dist > 0.0 {
            let rbar = 0.5 * r0;
            let area = std::f64::consts::PI * rbar * rbar;
            let coef = self.damp * area / dist;
            let f_on_2 = (k.v1 - k.v2) * coef;
            c.fn1 = -f_on_2;
            // power of the dashpot, `F_on_2 . (v2 - v1)`, for the energy budget
            c.en.damping = coef * (k.v1 - k.v2).norm_squared() * dt;
            c.pos = k.x2 + d * (k.r2 / r0);
            c.touching = true;
        } else {
            c.clear();
        }
    }
    fn reaches_apart(&self) -> bool {
        self.cutoff > 1.0
    }
    fn potential_energy(&self, _c: &Contact) -> f64 {
        0.0
    }
    fn initial_contact_point(&self) -> bool {
        false
    }
    fn force_field(&self, c: &Contact) -> crate::math::Vec3 {
        -c.force_on_1()
    }
    fn rotational(&self) -> bool {
        false
    }
}
