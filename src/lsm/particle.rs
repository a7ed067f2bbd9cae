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
    get!("getMass", |d: &ParticleData| Val::Float(d.mass)),
    get!("getRad", |d: &ParticleData| Val::Float(d.radius)),
    get!("getRadius", |d: &ParticleData| Val::Float(d.radius)),
    Method {
        sig: sig!("setTag"[req("tag", Int)]),
        body: |p, a, _| {
            p.borrow_mut().tag = a.i64("tag");
            Ok(Val::None)
        },
    },
];

const ROT_ONLY: &[Method<Particle>] = &[get!("getAngularVelocity", |d: &ParticleData| {
    Val::Vec3(d.angvel)
})];

const NROT_ONLY: &[Method<Particle>] = &[get!("getForce", |d: &ParticleData| Val::Vec3(d.force))];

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
