//! The rolling-resistance law (`RollingFrictionPrms`, paper eqs. 1-4) against hand-derived values:
//! two spheres of r = 1 mm overlapping by 1e-5 m (Fn = Kn delta = 3 N with Kn = 3e5), Ks = 2.7e5,
//! beta = 1, eta = 0.1, so kr = beta Ks r^2 = 0.27 N m/rad and M_max = eta r Fn = 3e-4 N m;
//! counter-rotating without slip (w2 = -w1 r1/r2) at 1 rad/s, dt = 1e-6: the relative rotation
//! per step is 2e-6 rad, so the moment grows by kr 2e-6 = 5.4e-7 N m per step and reaches the cap
//! after 556 steps.

use esys_rs::interactions::rolling::{RollingFriction, RollingRadius};
use esys_rs::interactions::rot_friction::RotFriction;
use esys_rs::interactions::{Contact, PairKin, PairLaw};
use esys_rs::math::Vec3;

const DT: f64 = 1e-6;

fn law(beta: f64, eta: f64) -> RollingFriction {
    RollingFriction {
        friction: RotFriction {
            normal_k: 3e5,
            dynamic_mu: 0.5774,
            static_mu: 0.5774,
            shear_k: 2.7e5,
            scaling: false,
            mean_r_scaling: true,
            two_d: false,
        },
        beta,
        eta,
        normal_damping: 0.0,
        shear_damping: 0.0,
        radius: RollingRadius::Mean,
    }
}

/// Equal spheres along x, spinning about z in opposite senses (no slip at the contact).
fn rolling_kin(w: f64) -> PairKin {
    PairKin {
        x1: Vec3::zeros(),
        x2: Vec3::new(2e-3 - 1e-5, 0.0, 0.0),
        v1: Vec3::zeros(),
        v2: Vec3::zeros(),
        w1: Vec3::new(0.0, 0.0, w),
        w2: Vec3::new(0.0, 0.0, -w),
        r1: 1e-3,
        r2: 1e-3,
        im1: 0.0,
        im2: 0.0,
    }
}

fn contact<L: PairLaw>(l: &L, r1: f64, r2: f64) -> Contact {
    let (k, ks) = l.stiffness(r1, r2);
    Contact::new(0, 1, Vec3::zeros(), k, ks, Vec3::zeros())
}

fn close(a: f64, b: f64, rel: f64) -> bool {
    (a - b).abs() <= rel * b.abs()
}

#[test]
fn elastic_ramp_then_plastic_cap_then_unloading() {
    let l = law(1.0, 0.1);
    let mut c = contact(&l, 1e-3, 1e-3);
    let k = rolling_kin(1.0);
    for _ in 0..100 {
        l.eval(&mut c, &k, DT);
    }
    // elastic: |M| = kr * 100 * 2e-6, opposing p1's rotation relative to p2 (+z)
    assert!(close(-c.mr.z, 0.27 * 100.0 * 2e-6, 1e-9), "{:e}", c.mr.z);
    assert!(c.mr.x.abs() < 1e-15 && c.mr.y.abs() < 1e-15);
    assert!(close(c.en.rolling, 0.5 * c.mr.z * c.mr.z / 0.27, 1e-12));
    assert_eq!(c.en.roll_plastic, 0.0);
    for _ in 100..1000 {
        l.eval(&mut c, &k, DT);
    }
    // plastic: capped at eta r Fn = 0.1 * 1e-3 * 3 N
    assert!(close(-c.mr.z, 3e-4, 1e-9), "{:e}", c.mr.z);
    // dissipated per capped step: M_max times the relative rotation, 3e-4 * 2e-6
    assert!(
        close(c.en.roll_plastic, 6e-10, 1e-6),
        "{:e}",
        c.en.roll_plastic
    );
    // unloading: reversing the spin unloads elastically along the same stiffness
    let back = rolling_kin(-1.0);
    for _ in 0..100 {
        l.eval(&mut c, &back, DT);
    }
    assert!(
        close(-c.mr.z, 3e-4 - 0.27 * 100.0 * 2e-6, 1e-9),
        "{:e}",
        c.mr.z
    );
    assert_eq!(c.en.roll_plastic, 0.0);
}

#[test]
fn moments_equal_and_opposite() {
    let l = law(1.0, 0.1);
    let mut c = contact(&l, 1e-3, 1e-3);
    let k = rolling_kin(1.0);
    for _ in 0..300 {
        l.eval(&mut c, &k, DT);
    }
    // the rolling moments on the two spheres cancel; what remains is the shear force's couple,
    // which vanishes without slip
    assert!(c.mr.norm() > 1e-5);
    assert!(
        (c.m1 + c.m2).norm() <= 1e-12 * c.mr.norm(),
        "{:?}",
        c.m1 + c.m2
    );
    assert!(close(c.m1.z, c.mr.z, 1e-9));
}

#[test]
fn no_moment_without_contact() {
    let l = law(1.0, 0.1);
    let mut c = contact(&l, 1e-3, 1e-3);
    for _ in 0..10 {
        l.eval(&mut c, &rolling_kin(1.0), DT);
    }
    assert!(c.mr.norm() > 0.0);
    let apart = PairKin {
        x2: Vec3::new(2e-3, 0.0, 0.0),
        ..rolling_kin(1.0)
    };
    l.eval(&mut c, &apart, DT);
    assert_eq!(c.mr, Vec3::zeros());
    assert_eq!(c.m1, Vec3::zeros());
    assert_eq!(c.m2, Vec3::zeros());
    assert!(!c.touching);
    // and the history restarts from zero when they touch again
    l.eval(&mut c, &rolling_kin(1.0), DT);
    assert!(close(-c.mr.z, 0.27 * 2e-6, 1e-9));
}

#[test]
fn rolling_radius_options() {
    // 0.5 mm + 1 mm pair (peers.md §1.2): mean r = 0.75 mm, harmonic 0.667 mm, YADE r1 r2 / min
    let (r1, r2) = (1e-3, 0.5e-3);
    let kin = PairKin {
        x2: Vec3::new(1.5e-3 - 1e-5, 0.0, 0.0),
        w1: Vec3::new(0.0, 0.0, 1.0),
        w2: Vec3::new(0.0, 0.0, -2.0),
        r1,
        r2,
        ..rolling_kin(1.0)
    };
    for (radius, r2k, rcap) in [
        (RollingRadius::Mean, 0.75e-3f64.powi(2), 0.75e-3),
        (
            RollingRadius::Harmonic,
            (2.0 * r1 * r2 / (r1 + r2)).powi(2),
            2.0 * r1 * r2 / (r1 + r2),
        ),
        (RollingRadius::Yade, r1 * r2, r2),
    ] {
        let l = RollingFriction {
            radius,
            ..law(1.0, 0.1)
        };
        let mut c = contact(&l, r1, r2);
        l.eval(&mut c, &kin, DT);
        // relative rotation 3 rad/s * dt
        assert!(
            close(-c.mr.z, 2.7e5 * r2k * 3e-6, 1e-9),
            "{radius:?}: {:e}",
            c.mr.z
        );
        for _ in 0..20000 {
            l.eval(&mut c, &kin, DT);
        }
        assert!(
            close(-c.mr.z, 0.1 * rcap * 3.0, 1e-9),
            "{radius:?}: {:e}",
            c.mr.z
        );
    }
}

/// A deterministic sequence of kinematics that loads, slides, separates and re-touches a pair.
fn wander(step: usize) -> PairKin {
    let s = step as f64;
    let gap = 1.5e-3 - 2e-5 * (0.3 + (s * 0.013).sin());
    PairKin {
        x1: Vec3::new(1e-7 * (s * 0.7).cos(), 0.0, 0.0),
        x2: Vec3::new(gap, 2e-7 * (s * 0.05).sin(), 1e-7 * (s * 0.11).cos()),
        v1: Vec3::new(0.0, 0.02 * (s * 0.031).sin(), 0.01),
        v2: Vec3::new(0.001, -0.01 * (s * 0.017).cos(), 0.0),
        w1: Vec3::new(3.0 * (s * 0.02).sin(), -1.0, 2.0),
        w2: Vec3::new(0.5, 4.0 * (s * 0.009).cos(), -1.0),
        r1: 1e-3,
        r2: 0.5e-3,
        im1: 1.0 / 1.1e-5,
        im2: 1.0 / 1.4e-6,
    }
}

#[test]
fn zero_rolling_equals_rot_friction_bitwise() {
    let l = law(0.0, 0.0);
    let rf = l.friction.clone();
    let mut a = contact(&l, 1e-3, 0.5e-3);
    let mut b = contact(&rf, 1e-3, 0.5e-3);
    let (mut touched, mut slid, mut parted) = (0, 0, 0);
    for s in 0..20000 {
        let k = wander(s);
        let was = a.touching;
        l.eval(&mut a, &k, DT);
        rf.eval(&mut b, &k, DT);
        touched += a.touching as u32;
        slid += a.slipping as u32;
        parted += (was && !a.touching) as u32;
        for (x, y) in [
            (a.fn1, b.fn1),
            (a.ft, b.ft),
            (a.m1, b.m1),
            (a.m2, b.m2),
            (a.pos, b.pos),
        ] {
            for d in 0..3 {
                assert_eq!(x[d].to_bits(), y[d].to_bits(), "step {s}");
            }
        }
        assert_eq!(a.slipping, b.slipping);
    }
    // the sequence covered sticking, sliding and separation
    assert!(
        touched > 1000 && slid > 100 && parted > 2,
        "{touched} {slid} {parted}"
    );
}

#[test]
fn normal_dashpot_force_and_no_attraction() {
    // equal spheres of mass m each (m_eff = m/2), approaching at 0.1 m/s
    let m = 1.1e-5;
    let l = RollingFriction {
        normal_damping: 0.3,
        ..law(1.0, 0.1)
    };
    let mut c = contact(&l, 1e-3, 1e-3);
    let k = PairKin {
        v1: Vec3::new(0.1, 0.0, 0.0),
        w1: Vec3::zeros(),
        w2: Vec3::zeros(),
        im1: 1.0 / m,
        im2: 1.0 / m,
        ..rolling_kin(0.0)
    };
    l.eval(&mut c, &k, DT);
    // c_n = 2 zeta sqrt(m_eff kn); on p1 (moving towards p2 along +x) the dashpot pushes back (-x)
    let cn = 2.0 * 0.3 * (0.5 * m * 3e5f64).sqrt();
    assert!(close(-c.fn1.x, 3.0 + cn * 0.1, 1e-9), "{}", c.fn1.x);
    assert!(close(c.en.damping, cn * 0.01 * DT, 1e-9));
    // separating fast: the dashpot would pull, the law stops at zero normal force
    let sep = PairKin {
        v1: Vec3::new(-100.0, 0.0, 0.0),
        ..k
    };
    let mut c = contact(&l, 1e-3, 1e-3);
    l.eval(&mut c, &sep, DT);
    assert!(c.fn1.x.abs() < 1e-12, "{}", c.fn1.x);
}
