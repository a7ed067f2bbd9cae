//! `RotSphere` and `NRotSphere`: the particle objects a deck makes (`RotSphere(id, posn, radius,
//! mass)`, then `sim.createParticle(p)`) or gets back as copies (`sim.getParticleList()`).

use super::sig::{req, Ty::*, P};
use super::{Class, Method, Obj, Val};
use crate::model::particles::ParticleData;
use crate::sig;
use std::cell::RefCell;
use std::rc::Rc;
use std::sync::LazyLock;

const PARTICLE: &[P] = &[
    req("id", Int),
    req("posn", Vec3),
    req("radius", Float),
    req("mass", Float),
];

/// A particle made in Python: ESyS gives it tag -1 (dossier §3.1, measured).
fn sphere(a: &super::Args, rot: bool) -> Val {
    let mut d = ParticleData::new(a.i64("id"), a.vec3("posn"), a.f64("radius"), a.f64("mass"));
    d.tag = -1;
    Val::Obj(Obj::Particle(Rc::new(RefCell::new(d)), rot))
}

pub const CLASSES: &[Class] = &[
    Class {
        module: "esys.lsm",
        sig: super::Sig {
            name: "RotSphere",
            overloads: &[PARTICLE],
        },
        new: |a, _| Ok(sphere(a, true)),
    },
    Class {
        module: "esys.lsm",
        sig: super::Sig {
            name: "NRotSphere",
            overloads: &[PARTICLE],
        },
        new: |a, _| Ok(sphere(a, false)),
    },
];

type Particle = RefCell<ParticleData>;

/// ESyS keeps a particle's force, and returns an acceleration as `F * (1/m)`; setting one stores
/// `F = a m` (measured bit for bit over 2000 random cases, reference_data/esys/findings/particle_api.md §1.2).
fn acceleration(d: &ParticleData) -> Val {
    Val::Vec3(d.force * (1.0 / d.mass))
}

/// The same for moments, with the sphere's `I = 0.4 m r r` (left to right).
fn angular_acceleration(d: &ParticleData) -> Val {
    Val::Vec3(d.moment * (1.0 / inertia(d)))
}

fn inertia(d: &ParticleData) -> f64 {
    0.4 * d.mass * d.radius * d.radius
}

/// Setting a position moves the particle but keeps its initial position, so ESyS's
/// `displacement` includes the shift (measured).
fn set_posn(d: &mut ParticleData, a: &super::Args) {
    d.pos = a.vec3("posn");
}

fn set_velocity(d: &mut ParticleData, a: &super::Args) {
    d.vel = a.vec3("velocity");
}

fn set_acceleration(d: &mut ParticleData, a: &super::Args) {
    d.force = a.vec3("acceleration") * d.mass;
}

fn set_force(d: &mut ParticleData, a: &super::Args) {
    d.force = a.vec3("force");
}

/// Methods both kinds of sphere have.
const COMMON: &[Method<Particle>] = &[
    get!(ParticleData, "getId", |d: &ParticleData| Val::Int(d.id)),
    get!(ParticleData, "getTag", |d: &ParticleData| Val::Int(d.tag)),
    get!(ParticleData, "getPosn", |d: &ParticleData| Val::Vec3(d.pos)),
    get!(ParticleData, "getPosition", |d: &ParticleData| Val::Vec3(
        d.pos
    )),
    get!(ParticleData, "getCenter", |d: &ParticleData| Val::Vec3(
        d.pos
    )),
    get!(ParticleData, "getCentre", |d: &ParticleData| Val::Vec3(
        d.pos
    )),
    get!(
        ParticleData,
        "getInitialPosn",
        |d: &ParticleData| Val::Vec3(d.init_pos)
    ),
    get!(ParticleData, "getInitialPosition", |d: &ParticleData| {
        Val::Vec3(d.init_pos)
    }),
    get!(ParticleData, "getVelocity", |d: &ParticleData| Val::Vec3(
        d.vel
    )),
    get!(ParticleData, "getLinearVelocity", |d: &ParticleData| {
        Val::Vec3(d.vel)
    }),
    get!(ParticleData, "getAcceleration", acceleration),
    get!(ParticleData, "getLinearAcceleration", acceleration),
    get!(ParticleData, "getMass", |d: &ParticleData| Val::Float(
        d.mass
    )),
    get!(ParticleData, "getRad", |d: &ParticleData| Val::Float(
        d.radius
    )),
    get!(ParticleData, "getRadius", |d: &ParticleData| Val::Float(
        d.radius
    )),
    set!(
        ParticleData,
        "setTag",
        "tag",
        Int,
        |d: &mut ParticleData, a: &super::Args| d.tag = a.i64("tag")
    ),
    set!(ParticleData, "setPosn", "posn", Vec3, set_posn),
    set!(ParticleData, "setPosition", "posn", Vec3, set_posn),
    set!(
        ParticleData,
        "setLinearVelocity",
        "velocity",
        Vec3,
        set_velocity
    ),
    set!(
        ParticleData,
        "setLinearAcceleration",
        "acceleration",
        Vec3,
        set_acceleration
    ),
];

const ROT_ONLY: &[Method<Particle>] = &[
    get!(ParticleData, "getAngularVelocity", |d: &ParticleData| {
        Val::Vec3(d.angvel)
    }),
    get!(ParticleData, "getAngularAcceleration", angular_acceleration),
    get!(ParticleData, "getOrientation", |d: &ParticleData| {
        super::util::quaternion([d.quat.w, d.quat.i, d.quat.j, d.quat.k])
    }),
    set!(
        ParticleData,
        "setAngularVelocity",
        "angularVelocity",
        Vec3,
        |d: &mut ParticleData, a: &super::Args| { d.angvel = a.vec3("angularVelocity") }
    ),
    set!(
        ParticleData,
        "setAngularAcceleration",
        "angularAcceleration",
        Vec3,
        |d: &mut ParticleData, a: &super::Args| {
            d.moment = a.vec3("angularAcceleration") * inertia(d)
        }
    ),
    // stored as given, not normalised (measured)
    Method {
        sig: sig!("setOrientation"[req("orientation", Any)]),
        body: |p, a, _| {
            let q = super::util::quaternion_of(a.get("orientation")).ok_or_else(|| {
                super::LsmError::arg(
                    0,
                    format!(
                        "setOrientation() needs a Quaternion, found {}",
                        a.get("orientation").type_name()
                    ),
                )
            })?;
            p.borrow_mut().quat = crate::math::Quat::new(q[0], q[1], q[2], q[3]);
            Ok(Val::None)
        },
    },
];

/// (ESyS 2.3.5's NRotSphere force and acceleration accessors crash or hang, measured; esys-rs
/// gives the values they are documented to give.)
const NROT_ONLY: &[Method<Particle>] = &[
    get!(ParticleData, "getForce", |d: &ParticleData| Val::Vec3(
        d.force
    )),
    get!(
        ParticleData,
        "getLinearForce",
        |d: &ParticleData| Val::Vec3(d.force)
    ),
    set!(ParticleData, "setVelocity", "velocity", Vec3, set_velocity),
    set!(
        ParticleData,
        "setAcceleration",
        "acceleration",
        Vec3,
        set_acceleration
    ),
    set!(ParticleData, "setForce", "force", Vec3, set_force),
    set!(ParticleData, "setLinearForce", "force", Vec3, set_force),
];

static ROT: LazyLock<Vec<Method<Particle>>> =
    LazyLock::new(|| COMMON.iter().chain(ROT_ONLY).copied().collect());
static NROT: LazyLock<Vec<Method<Particle>>> =
    LazyLock::new(|| COMMON.iter().chain(NROT_ONLY).copied().collect());

/// The methods of a `RotSphere` (`rot`) or an `NRotSphere`.
pub fn methods(rot: bool) -> &'static [Method<Particle>] {
    if rot {
        &ROT
    } else {
        &NROT
    }
}
