//! Frictional contact between rotational spheres: ESyS `RotFrictionPrms` and `FrictionPrms`
//! (Model/RotFricInteraction.cpp, dossier §4.3). The law of the column-collapse case.
//!
//! Normal: `F_on_p2 = D k (|D| - r0)/|D|` while `|D| < r0`, at `pos = x2 + (R2/r0) D`.
//! Tangential: the contact point's velocity on each sphere `vp_i = v_i + w_i x (pos - x_i)`,
//! `ds = (vp2 - vp1) dt` minus its normal part, `Ft += ks ds` (no re-projection of the old Ft).
//! Coulomb: the installed ESyS 2.3.5 tests `|Ft| > mu_s |Fn|` at every step and, when exceeded,
//! rescales to `mu_d |Fn|` (measured: a saw-tooth between mu_d Fn and mu_s Fn under steady sliding
//! when mu_s != mu_d); we do the same. Moments `M1 = (pos - x1) x Ft`, `M2 = (pos - x2) x (-Ft)`.
//! Ft resets to zero whenever the pair is apart.
//! Stiffness with scaling (3D): `k = K effA/effL`, `effR = (R1+R2)/2` (meanR_scaling) or
//! `min(R1,R2)`, `effA = effR^2`, `effL = R1+R2`; same for ks. `FrictionPrms(E, nu, ...)` is this law
//! with `K = pi E`, `KS = pi E/(2(1+nu))` and scaling on.

use super::{linear_contact, rot_friction_shear, spring_energy, Contact, PairKin, PairLaw};

#[derive(Debug, Clone)]
pub struct RotFriction {
    pub normal_k: f64,
    pub dynamic_mu: f64,
    pub static_mu: f64,
    pub shear_k: f64,
    pub scaling: bool,
    pub mean_r_scaling: bool,
    /// 2D mode: no stiffness scaling at all (dossier §8.3; the deck_2d reference).
    pub two_d: bool,
}

impl PairLaw for RotFriction {
    fn stiffness(&self, r1: f64, r2: f64) -> (f64, f64) {
        if !self.scaling || self.two_d {
            return (self.normal_k, self.shear_k);
        }
        let eff_r = if self.mean_r_scaling {
            0.5 * (r1 + r2)
        } else {
            r1.min(r2)
        };
        let eff_l = r1 + r2;
        let eff_a = eff_r * eff_r;
        (self.normal_k * eff_a / eff_l, self.shear_k * eff_a / eff_l)
    }

    fn eval(&self, c: &mut Contact, k: &PairKin, dt: f64) {
        let Some((f_on_2, d, dist2)) = linear_contact(c, k) else {
            return;
        };
        rot_friction_shear(
            c,
            k,
            &d,
            dist2,
            f_on_2.norm(),
            self.static_mu,
            self.dynamic_mu,
            dt,
        );
    }

    fn potential_energy(&self, c: &Contact) -> f64 {
        spring_energy(c)
    }

    fn rotational(&self) -> bool {
        true
    }
}
