//! `esys.lsm.util`: `Vec3` and `BoundingBox`. (Vec3 arithmetic and indexing are operators, done
//! by the front end's language; the named methods are here.)

use super::sig::{opt, req, Def, Ty::*};
use super::{Class, Method, Val};
use crate::math::{v3, Vec3};
use crate::sig;

pub const CLASSES: &[Class] = &[
    Class {
        module: "esys.lsm.util",
        sig: sig!("Vec3" [opt("x", Float, Def::Float(0.0)), opt("y", Float, Def::Float(0.0)), opt("z", Float, Def::Float(0.0))]),
        new: |a, _| Ok(Val::Vec3(v3(a.f64("x"), a.f64("y"), a.f64("z")))),
    },
    Class {
        module: "esys.lsm.util",
        sig: sig!("BoundingBox" [req("minPt", Vec3), req("maxPt", Vec3)]),
        new: |a, _| Ok(Val::BBox(a.vec3("minPt"), a.vec3("maxPt"))),
    },
];

fn floats(v: &Vec3) -> Vec<Val> {
    vec![Val::Float(v.x), Val::Float(v.y), Val::Float(v.z)]
}

pub const VEC3_METHODS: &[Method<Vec3>] = &[
    Method {
        sig: sig!("dot"[req("v", Vec3)]),
        body: |v, a, _| Ok(Val::Float(v.dot(&a.vec3("v")))),
    },
    Method {
        sig: sig!("cross"[req("v", Vec3)]),
        body: |v, a, _| Ok(Val::Vec3(v.cross(&a.vec3("v")))),
    },
    Method {
        sig: sig!("norm" []),
        body: |v, _, _| Ok(Val::Float(v.norm())),
    },
    Method {
        sig: sig!("toList" []),
        body: |v, _, _| Ok(Val::List(floats(v))),
    },
    Method {
        sig: sig!("toTuple" []),
        body: |v, _, _| Ok(Val::Tuple(floats(v))),
    },
];

pub const BBOX_METHODS: &[Method<(Vec3, Vec3)>] = &[
    Method {
        sig: sig!("getMinPt" []),
        body: |b, _, _| Ok(Val::Vec3(b.0)),
    },
    Method {
        sig: sig!("getMaxPt" []),
        body: |b, _, _| Ok(Val::Vec3(b.1)),
    },
];
