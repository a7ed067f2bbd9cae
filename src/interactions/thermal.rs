//! ESyS `RotThermalFrictionPrms(name, normalK, dynamicMu, staticMu, shearK, diffusivity)` and
//! `RotThermalElasticPrms(name, normalK, diffusivity)` as Debian's ESyS 2.3.5 computes them: a
//! normal spring and nothing else — no tangential force, no moment, no heat flow (the friction
//! and diffusivity arguments change no number; measured: reference_data/esys/findings/thermal.md
//! §2, 4776 of 4776 accelerations exact for each law).
//!
//! `k = normalK (2 m^2 / r0)` with `m = min(R1, R2)`, `r0 = R1 + R2`, while `|D|^2 < r0^2`,
//! `D = x1 - x2`; the force on p2 is `D (k (|D| - r0)/|D|)` (friction) or, component by
//! component, `((D/|D|) k)(|D| - r0)` (elastic: the grouping differs in the last bit). The saved
//! `force` is the force on p2; the elastic law's `potential_energy` is always 0 in ESyS, the
//! friction law's `0.5 |F|^2 / k`.

use super::{linear_normal, spring_energy, Contact, PairKin, PairLaw};

#[derive(Debug, Clone)]
pub struct Thermal {
    pub normal_k: f64,
    /// `RotThermalElasticPrms` (else `RotThermalFrictionPrms`).
    pub elastic: bool,
}

impl PairLaw for Thermal {
    fn stiffness(&self, r1: f64, r2: f64) -> (f64, f64) {
        let m = r1.min(r2);
        (self.normal_k * (2.0 * m * m / (r1 + r2)), 0.0)
    }
    fn eval(&self, c: &mut Contact, k: &PairKin, _dt: f64) {
        let Some((f_on_2, pos, d, dist2)) = linear_normal(k, c.k) else {
            c.clear();
            return;
        };
        // the elastic law groups its force per component: ((D/|D|) k)(|D| - r0)
        c.fn1 = if self.elastic {
            let dist = dist2.sqrt();
            -((d / dist) * c.k * (dist - (k.r1 + k.r2)))
        } else {
            -f_on_2
        };
        c.pos = pos;
        c.touching = true;
    }
    fn potential_energy(&self, c: &Contact) -> f64 {
        if self.elastic {
            0.0
        } else {
            spring_energy(c)
        }
    }
    /// A new friction interaction's contact point is the creation formula `x2 + D (R2/r0)`, an
    /// elastic one's the origin (measured: the interaction force files of the two thermal cases
    /// for pairs not touching yet).
    fn initial_contact_point(&self) -> bool {
        !self.elastic
    }
    /// The force on p2; apart, the friction law prints `0` and the elastic one `-0` (measured).
    fn force_field(&self, c: &Contact) -> crate::math::Vec3 {
        if self.elastic {
            -c.force_on_1()
        } else {
            crate::math::Vec3::zeros() - c.force_on_1()
        }
    }
    /// ESyS's `count` here is every interaction of the group, touching or not (measured: 5 where
    /// 2 pairs touch).
    fn count(&self, _: &Contact) -> f64 {
        1.0
    }
    fn rotational(&self) -> bool {
        true
    }
}
