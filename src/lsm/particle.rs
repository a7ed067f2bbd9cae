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

/// A getter row: `name()` returns `f(particle)`.
macro_rules! get {
    ($name:literal, $f:expr) => {
        Method {
            sig: sig!($name []),
            body: |p: &Particle, _, _| Ok($f(&*p.borrow())),
        }
    };
}

/// A setter row: `name(v)` with one argument `$key` of type `$ty` does `$f(particle, args)`.
macro_rules! set {
    ($name:literal, $key:literal, $ty:expr, $f:expr) => {
        Method {
            sig: sig!($name[req($key, $ty)]),
            body: |p: &Particle, a, _| {
                $f(&mut *p.borrow_mut(), a);
                Ok(Val::None)
            },
        }
    };
}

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
    get!("getId", |d: &ParticleData| Val::Int(d.id)),
    get!("getTag", |d: &ParticleData| Val::Int(d.tag)),
    get!("getPosn", |d: &ParticleData| Val::Vec3(d.pos)),
    get!("getPosition", |d: &ParticleData| Val::Vec3(d.pos)),
    get!("getCenter", |d: &ParticleData| Val::Vec3(d.pos)),
    get!("getCentre", |d: &ParticleData| Val::Vec3(d.pos)),
    get!("getInitialPosn", |d: &ParticleData| Val::Vec3(d.init_pos)),
    get!("getInitialPosition", |d: &ParticleData| Val::Vec3(
        d.init_pos
    )),
    get!("getVelocity", |d: &ParticleData| Val::Vec3(d.vel)),
    get!("getLinearVelocity", |d: &ParticleData| Val::Vec3(d.vel)),
    get!("getAcceleration", acceleration),
    get!("getLinearAcceleration", acceleration),
    get!("getMass", |d: &ParticleData| Val::Float(d.mass)),
    get!("getRad", |d: &ParticleData| Val::Float(d.radius)),
    get!("getRadius", |d: &ParticleData| Val::Float(d.radius)),
    set!(
        "setTag",
        "tag",
        Int,
        |d: &mut ParticleData, a: &super::Args| d.tag = a.i64("tag")
    ),
    set!("setPosn", "posn", Vec3, set_posn),
    set!("setPosition", "posn", Vec3, set_posn),
    set!("setLinearVelocity", "velocity", Vec3, set_velocity),
    set!(
        "setLinearAcceleration",
        "acceleration",
        Vec3,
        set_acceleration
    ),
];

const ROT_ONLY: &[Method<Particle>] = &[
    get!("getAngularVelocity", |d: &ParticleData| Val::Vec3(d.angvel)),
    get!("getAngularAcceleration", angular_acceleration),
    get!("getOrientation", |d: &ParticleData| {
        super::util::quaternion([d.quat.w, d.quat.i, d.quat.j, d.quat.k])
    }),
    set!(
        "setAngularVelocity",
        "angularVelocity",
        Vec3,
        |d: &mut ParticleData, a: &super::Args| { d.angvel = a.vec3("angularVelocity") }
    ),
    set!(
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
    get!("getForce", |d: &ParticleData| Val::Vec3(d.force)),
    get!("getLinearForce", |d: &ParticleData| Val::Vec3(d.force)),
    set!("setVelocity", "velocity", Vec3, set_velocity),
    set!("setAcceleration", "acceleration", Vec3, set_acceleration),
    set!("setForce", "force", Vec3, set_force),
    set!("setLinearForce", "force", Vec3, set_force),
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
