//! Time integration exactly as ESyS 2.3.5 (Model/Particle.cpp, RotParticle.cpp; dossier §5.2):
//! first-order symplectic Euler, `v += F/m dt; x += v dt`, and for rotational spheres
//! `w += M/I dt; q += dt/2 (0, w) q; q /= |q|` with a scalar inertia and no gyroscopic term.
//! Non-dynamic particles are not moved but keep any velocity set on them (contact laws use it);
//! non-rotational ones have `w = 0`.

use crate::math::Quat;
use crate::model::particles::Particles;
use rayon::prelude::*;

pub fn integrate(p: &mut Particles, dt: f64, rotational_type: bool) {
    let n = p.len();
    let (force, moment, mass, inertia) = (&p.force, &p.moment, &p.mass, &p.inertia);
    let (dynamic, rotational, translational) = (&p.dynamic, &p.rotational, &p.translational);
    let step = |i: usize,
                pos: &mut crate::math::Vec3,
                vel: &mut crate::math::Vec3,
                w: &mut crate::math::Vec3,
                q: &mut Quat| {
        if dynamic[i] && translational[i] {
            *vel += force[i] * (dt / mass[i]);
            *pos += *vel * dt;
        }
        if rotational_type {
            if dynamic[i] && rotational[i] {
                *w += moment[i] * (dt / inertia[i]);
                let wq = Quat::new(0.0, w.x, w.y, w.z);
                *q += (wq * *q) * (0.5 * dt);
                let norm = q.norm();
                *q /= norm;
            } else {
                *w = crate::math::Vec3::zeros();
            }
        }
    };
    if n >= 2048 {
        p.pos
            .par_iter_mut()
            .zip(p.vel.par_iter_mut())
            .zip(p.angvel.par_iter_mut().zip(p.quat.par_iter_mut()))
            .enumerate()
            .with_min_len(512)
            .for_each(|(i, ((pos, vel), (w, q)))| step(i, pos, vel, w, q));
    } else {
        for i in 0..n {
            step(i, &mut p.pos[i], &mut p.vel[i], &mut p.angvel[i], &mut p.quat[i]);
        }
    }
}
