//! Linear elastic repulsion: ESyS `NRotElasticPrms` (Model/ElasticInteraction.cpp) and
//! `RotElasticPrms` (Model/RotElasticInteraction.cpp), dossier §4.1 and §4.4.
//!
//! `F_on_p2 = D k (|D| - r0)/|D|`, `D = x1 - x2`, `r0 = R1 + R2`, only while `|D| < r0`; no moment.
//! Stiffness, 3D: NRotElastic with scaling `k = K effA/effL`, `effR = r0/2`, `effA = effR^2`,
//! `effL = r0` (so `K r0/4`); without scaling `k = K`. RotElastic is always scaled with
//! `k = K (R1+R2)/2` — ESyS drops its `scaling` flag on the way to the workers (measured: 225 N/m
//! for K = 3e5, r0 = 1.5 mm with scaling False and True alike).

use super::{linear_normal, Contact, PairKin, PairLaw};

#[derive(Debug, Clone)]
pub struct NRotElastic {
    pub normal_k: f64,
    pub scaling: bool,
}

impl PairLaw for NRotElastic {
    fn stiffness(&self, r1: f64, r2: f64) -> (f64, f64) {
        if self.scaling {
            let r0 = r1 + r2;
            let eff_r = 0.5 * r0;
            (self.normal_k * (eff_r * eff_r) / r0, 0.0)
        } else {
            (self.normal_k, 0.0)
        }
    }
    fn eval(&self, c: &mut Contact, k: &PairKin, _dt: f64) {
        elastic_eval(c, k)
    }
    fn potential_energy(&self, c: &Contact) -> f64 {
        if c.touching {
            0.5 * c.fn1.norm_squared() / c.k
        } else {
            0.0
        }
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

#[derive(Debug, Clone)]
pub struct RotElastic {
    pub normal_k: f64,
}

impl PairLaw for RotElastic {
    fn stiffness(&self, r1: f64, r2: f64) -> (f64, f64) {
        (0.5 * (r1 + r2) * self.normal_k, 0.0)
    }
    fn eval(&self, c: &mut Contact, k: &PairKin, _dt: f64) {
        elastic_eval(c, k)
    }
    fn potential_energy(&self, c: &Contact) -> f64 {
        if c.touching {
            0.5 * c.fn1.norm_squared() / c.k
        } else {
            0.0
        }
    }
    fn initial_contact_point(&self) -> bool {
        false
    }
    fn force_field(&self, c: &Contact) -> crate::math::Vec3 {
        -c.force_on_1()
    }
    fn rotational(&self) -> bool {
        true
    }
}

fn elastic_eval(c: &mut Contact, k: &PairKin) {
    match linear_normal(k, c.k) {
        Some((f_on_2, pos, _, _)) => {
            c.fn1 = -f_on_2;
            c.pos = pos;
            c.touching = true;
        }
        None => c.clear(),
    }
}
