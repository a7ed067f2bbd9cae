//! Contact laws against hand-derived values (dossier §4 known answers, measured in ESyS too):
//! two spheres R1 = 1 mm, R2 = 0.5 mm overlapping by 1e-5 m, K = 3e5, KS = 2.7e5, p2 sliding at
//! 0.01 m/s tangentially, dt = 1e-6.

use esys_rs::interactions::elastic::{Elastic, ElasticScaling};
use esys_rs::interactions::friction::NRotFriction;
use esys_rs::interactions::rot_friction::RotFriction;
use esys_rs::interactions::{Contact, PairKin, PairLaw};
use esys_rs::math::Vec3;

fn kin() -> PairKin {
    PairKin {
        x1: Vec3::zeros(),
        x2: Vec3::new(1.5e-3 - 1e-5, 0.0, 0.0),
        v1: Vec3::zeros(),
        v2: Vec3::new(0.0, 0.01, 0.0),
        w1: Vec3::zeros(),
        w2: Vec3::zeros(),
        r1: 1e-3,
        r2: 0.5e-3,
        im1: 0.0,
        im2: 0.0,
    }
}

fn contact<L: PairLaw>(l: &L) -> Contact {
    let (k, ks) = l.stiffness(1e-3, 0.5e-3);
    Contact::new(0, 1, Vec3::zeros(), k, ks, Vec3::zeros())
}

fn rot_friction(mu_d: f64, mu_s: f64) -> RotFriction {
    RotFriction {
        normal_k: 3e5,
        dynamic_mu: mu_d,
        static_mu: mu_s,
        shear_k: 2.7e5,
        scaling: false,
        mean_r_scaling: true,
        two_d: false,
    }
}

fn close(a: f64, b: f64, rel: f64) -> bool {
    (a - b).abs() <= rel * b.abs()
}

#[test]
fn normal_force_and_scalings() {
    let rf = rot_friction(0.5774, 0.5774);
    let mut c = contact(&rf);
    rf.eval(&mut c, &kin(), 1e-6);
    // F = K delta = 3 N, repulsive: p1 pushed to -x
    assert!(close(-c.fn1.x, 3.0, 1e-9), "{}", c.fn1.x);
    // scaled: k = K (r0/2)^2 / r0 = K r0 / 4 -> 0.001125 N at this overlap (dossier §4.3 / §9)
    let rs = RotFriction {
        scaling: true,
        ..rf.clone()
    };
    let mut c = contact(&rs);
    rs.eval(&mut c, &kin(), 1e-6);
    assert!(close(-c.fn1.x, 0.001125, 1e-9), "{}", c.fn1.x);
    // NRotFriction scaled: k = K (R1+R2)/2, twice the above (0.00225 N)
    let nf = NRotFriction {
        normal_k: 3e5,
        mu: 0.5774,
        shear_k: 2.7e5,
        scaling: true,
    };
    let mut c = contact(&nf);
    nf.eval(&mut c, &kin(), 1e-6);
    assert!(close(-c.fn1.x, 0.00225, 1e-9));
    // NRotElastic scaled: K r0 / 4 like RotFriction
    let ne = Elastic {
        normal_k: 3e5,
        scaling: ElasticScaling::MeanArea,
        rotational: false,
    };
    assert!(close(ne.stiffness(1e-3, 0.5e-3).0, 112.5, 1e-12));
}

#[test]
fn shear_spring_ramps_then_caps_and_moments_balance() {
    let rf = rot_friction(0.5774, 0.5774);
    let mut c = contact(&rf);
    for n in 1..=1000 {
        rf.eval(&mut c, &kin(), 1e-6);
        let expect = (0.0027 * n as f64).min(0.5774 * 3.0);
        assert!(
            close(c.ft.y, expect, 1e-9),
            "step {n}: Ft {} vs {expect}",
            c.ft.y
        );
    }
    assert!(c.slipping);
    // p1 feels +Ft and p2 -Ft; moments about each centre from the contact point
    let m1 = (c.pos - Vec3::zeros()).cross(&c.ft);
    assert!((c.m1 - m1).norm() < 1e-15);
    assert!((c.m2 - (c.pos - kin().x2).cross(&(-c.ft))).norm() < 1e-15);
}

#[test]
fn saw_tooth_between_static_and_dynamic_mu() {
    // installed ESyS: tests |Ft| > mu_s Fn each step, then rescales to mu_d Fn (1.7994 -> 1.2 N)
    let rf = rot_friction(0.4, 0.6);
    let mut c = contact(&rf);
    let mut peak: f64 = 0.0;
    let mut drops = 0;
    let mut prev = 0.0;
    for _ in 0..1000 {
        rf.eval(&mut c, &kin(), 1e-6);
        peak = peak.max(c.ft.y);
        if c.ft.y < prev {
            drops += 1;
            assert!(close(c.ft.y, 1.2, 1e-9), "drop to mu_d Fn");
        }
        prev = c.ft.y;
    }
    assert!(
        close(peak, 1.7982, 1e-3) || close(peak, 1.7994, 1e-3),
        "peak {peak}"
    );
    assert!(drops >= 1);
}

#[test]
fn apart_means_no_force_and_history_reset() {
    let rf = rot_friction(0.5774, 0.5774);
    let mut c = contact(&rf);
    rf.eval(&mut c, &kin(), 1e-6);
    assert!(c.ft.norm() > 0.0);
    let apart = PairKin {
        x2: Vec3::new(1.5e-3, 0.0, 0.0),
        ..kin()
    }; // exactly touching counts as apart
    rf.eval(&mut c, &apart, 1e-6);
    assert_eq!(c.force_on_1(), Vec3::zeros());
    assert!(!c.touching);
}
