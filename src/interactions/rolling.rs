//! Rolling resistance between rotational spheres: the esys-rs extension `RollingFrictionPrms`
//! (not part of ESyS-Particle 2.3.5, which has no rolling law). It is the law of the seed paper
//! (Utili et al. 2015, eqs. 1-4, `../shared/paper/utili2015-column-collapse.txt` lines 89-117):
//!
//! - normal and tangential exactly as [`RotFriction`] (linear `Fn = Kn Un`, incremental
//!   `Ft += Ks dUs` with the Coulomb cap, ESyS's contact point and kinematics), so that with
//!   `beta = eta = 0` and no damping the two laws give the same bits;
//! - rolling (eq. 3): an incremental elastic moment `Me += kr dtheta_r`, `kr = beta Ks r^2`, where
//!   `dtheta_r = (w1 - w2) dt` with its component along the contact normal removed (no twisting
//!   moment, as in LIGGGHTS epsd3 and YADE CohFrict with alphaKtw = 0); the stored moment is
//!   re-projected onto the current tangent plane every step (YADE rotates it with the contact
//!   frame; LIGGGHTS does not: the differences are second order in the contact rotation);
//! - plastic cap (eq. 4): `|Me| <= M_max = eta r Fn`, with `Fn` the elastic normal force;
//! - optional viscous contact damping with damping ratios `zeta_n`, `zeta_s` (the paper's
//!   alpha = 0.3): `c = 2 zeta sqrt(m_eff k)`, `m_eff = m1 m2/(m1+m2)` (a non-dynamic particle
//!   counts as infinitely heavy), on the normal relative velocity and, in steps without sliding,
//!   on the tangential velocity of the contact point (as LIGGGHTS does). The normal dashpot is
//!   limited so the normal force never becomes attractive. For a linear spring-dashpot the
//!   restitution is `e = exp(-pi zeta / sqrt(1 - zeta^2))` (0.37 at zeta = 0.3).
//!
//! The radius `r` of the rolling law is the pair's mean radius `(r1+r2)/2` by default (the paper:
//! "r being the average particle radius"). `rollingRadius="harmonic"` uses `2 r1 r2/(r1+r2)` (what
//! LIGGGHTS epsd3 gives with rmu = 2 eta, rollingStiffness = 4 beta Ks/Kn/rmu^2), and
//! `rollingRadius="yade"` uses YADE CohFrictMat's choices, `kr = beta Ks r1 r2` and
//! `M_max = eta min(r1, r2) Fn` (../shared/research/peers.md §1.2). All three agree for equal
//! spheres.
//!
//! Storage: `fn1` holds the normal spring force plus both dashpot forces (the part of the force
//! without history), `ft` the shear spring, `mr` the rolling moment on p1.

use super::rot_friction::RotFriction;
use super::{linear_contact, rot_friction_shear, Contact, PairKin, PairLaw};
use crate::math::Vec3;

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum RollingRadius {
    Mean,
    Harmonic,
    Yade,
}

impl RollingRadius {
    pub fn parse(s: &str) -> Option<RollingRadius> {
        match s {
            "mean" => Some(RollingRadius::Mean),
            "harmonic" => Some(RollingRadius::Harmonic),
            "yade" => Some(RollingRadius::Yade),
            _ => None,
        }
    }

    /// (r^2 in kr, r in M_max) for a pair of radii.
    fn radii(self, r1: f64, r2: f64) -> (f64, f64) {
        match self {
            RollingRadius::Mean => {
                let r = 0.5 * (r1 + r2);
                (r * r, r)
            }
            RollingRadius::Harmonic => {
                let r = 2.0 * r1 * r2 / (r1 + r2);
                (r * r, r)
            }
            RollingRadius::Yade => (r1 * r2, r1.min(r2)),
        }
    }
}

#[derive(Debug, Clone)]
pub struct RollingFriction {
    /// Normal, shear and Coulomb part, with its stiffness scaling options.
    pub friction: RotFriction,
    pub beta: f64,
    pub eta: f64,
    pub normal_damping: f64,
    pub shear_damping: f64,
    pub radius: RollingRadius,
}

impl RollingFriction {
    fn rolls(&self) -> bool {
        self.beta > 0.0
    }
    fn damped(&self) -> bool {
        self.normal_damping > 0.0 || self.shear_damping > 0.0
    }

    /// The contact dashpots (see the module header), added to `fn1` and the moments.
    #[allow(clippy::too_many_arguments)]
    fn damp(
        &self,
        c: &mut Contact,
        k: &PairKin,
        n: &Vec3,
        vp1: Vec3,
        vp2: Vec3,
        fn_abs: f64,
        dt: f64,
    ) {
        let im = k.im1 + k.im2;
        if !self.damped() || im <= 0.0 {
            return;
        }
        let m_eff = 1.0 / im;
        let vn = (k.v1 - k.v2).dot(n);
        let cn = 2.0 * self.normal_damping * (m_eff * c.k).sqrt();
        // the dashpot may cancel the spring but never pull the spheres together
        let fdn = (-cn * vn).max(-fn_abs);
        let mut fd = n * fdn;
        let mut power = -fdn * vn;
        if !c.slipping && self.shear_damping > 0.0 {
            let dv = vp2 - vp1;
            let vt = dv - n * dv.dot(n);
            let ct = 2.0 * self.shear_damping * (m_eff * c.ks).sqrt();
            let fdt = vt * ct;
            c.m1 += (c.pos - k.x1).cross(&fdt);
            c.m2 += (c.pos - k.x2).cross(&(-fdt));
            fd += fdt;
            power += ct * vt.norm_squared();
        }
        c.fn1 += fd;
        c.en.damping = power * dt;
    }
}

impl PairLaw for RollingFriction {
    fn stiffness(&self, r1: f64, r2: f64) -> (f64, f64) {
        self.friction.stiffness(r1, r2)
    }

    fn eval(&self, c: &mut Contact, k: &PairKin, dt: f64) {
        let f = &self.friction;
        let Some((f_on_2, d, dist2)) = linear_contact(c, k) else {
            return;
        };
        let fn_abs = f_on_2.norm();
        let (vp1, vp2) = rot_friction_shear(c, k, &d, dist2, fn_abs, f.static_mu, f.dynamic_mu, dt);
        c.en.normal = 0.5 * fn_abs * fn_abs / c.k;
        c.en.shear = if c.ks > 0.0 {
            0.5 * c.ft.norm_squared() / c.ks
        } else {
            0.0
        };
        c.en.roll_plastic = 0.0;
        c.en.damping = 0.0;
        if !self.rolls() && !self.damped() {
            return;
        }
        let n = d / dist2.sqrt();
        if self.rolls() {
            let (r2_k, r_cap) = self.radius.radii(k.r1, k.r2);
            let kr = self.beta * c.ks * r2_k;
            if kr <= 0.0 {
                // no shear stiffness: no rolling spring either
                return self.damp(c, k, &n, vp1, vp2, fn_abs, dt);
            }
            let mut dth = (k.w1 - k.w2) * dt;
            dth -= n * dth.dot(&n);
            let mut mr = c.mr - n * c.mr.dot(&n);
            // eq. 3: the moment on p1 resists p1's rotation relative to p2
            mr -= dth * kr;
            let m_abs = mr.norm();
            let m_max = self.eta * r_cap * fn_abs;
            if m_abs > m_max {
                mr *= if m_abs > 0.0 { m_max / m_abs } else { 0.0 };
                // plastic work: the capped moment times the rotation the spring did not take
                c.en.roll_plastic = m_max * (m_abs - m_max) / kr;
            }
            c.en.rolling = 0.5 * mr.norm_squared() / kr;
            c.mr = mr;
            c.m1 += mr;
            c.m2 -= mr;
        }
        self.damp(c, k, &n, vp1, vp2, fn_abs, dt);
    }
    fn potential_energy(&self, c: &Contact) -> f64 {
        let [a, b, r] = self.energies(c);
        a + b + r
    }

    fn energies(&self, c: &Contact) -> [f64; 3] {
        if !c.touching {
            return [0.0; 3];
        }
        [c.en.normal, c.en.shear, c.en.rolling]
    }

    fn needs_mass(&self) -> bool {
        self.damped()
    }

    fn rotational(&self) -> bool {
        true
    }
}
