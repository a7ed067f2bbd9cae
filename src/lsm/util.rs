//! `esys.lsm.util`: `Vec3`, `BoundingBox`, `BoundingSphere` and `Quaternion` (also exported by
//! `esys.lsm.geometry`). (Vec3 arithmetic and indexing are operators, done
//! by the front end's language; the named methods are here.)

use super::sig::{opt, req, Def, Ty::*};
use super::{Class, Method, Obj, Val};
use crate::math::{v3, Vec3};
use crate::sig;
use std::cell::RefCell;
use std::rc::Rc;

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
    Class {
        module: "esys.lsm.util",
        sig: sig!("BoundingSphere" [opt("centrePt", Vec3, Def::Absent), opt("radius", Float, Def::Float(0.0))]),
        new: |a, _| {
            let c = if a.has("centrePt") {
                a.vec3("centrePt")
            } else {
                Vec3::zeros()
            };
            Ok(Val::Obj(Obj::Native(Rc::new(BoundingSphere {
                centre: c,
                radius: a.f64("radius"),
            }))))
        },
    },
    Class {
        module: "esys.lsm.util",
        sig: QUATERNION,
        new: new_quaternion,
    },
    Class {
        module: "esys.lsm.geometry",
        sig: QUATERNION,
        new: new_quaternion,
    },
];

/// `Quaternion()` is the identity (measured).
const QUATERNION: super::Sig = sig!("Quaternion" [opt("q0", Float, Def::Float(1.0)), opt("q1", Float, Def::Float(0.0)), opt("q2", Float, Def::Float(0.0)), opt("q3", Float, Def::Float(0.0))]);

fn new_quaternion(a: &super::Args, _: &mut dyn super::Host) -> super::Ret {
    Ok(quaternion([
        a.f64("q0"),
        a.f64("q1"),
        a.f64("q2"),
        a.f64("q3"),
    ]))
}

/// A new `Quaternion` object.
pub fn quaternion(q: [f64; 4]) -> Val {
    Val::Obj(Obj::Quat(Rc::new(RefCell::new(q))))
}

/// The components of a `Quaternion` value.
pub fn quaternion_of(v: &Val) -> Option<[f64; 4]> {
    match v {
        Val::Obj(Obj::Quat(q)) => Some(*q.borrow()),
        _ => None,
    }
}

/// ESyS's `asAngleAxis()`: the Vec3 `angle * axis` with `angle = 2 acos(q0)` (q0 as it is, not
/// normalised) and `axis = v/|v|`; the identity gives NaNs (measured, and `asAngleAxisPair()`
/// returns the same Vec3, not a pair).
fn angle_axis(q: &RefCell<[f64; 4]>) -> Val {
    let q = *q.borrow();
    let v = v3(q[1], q[2], q[3]);
    let angle = 2.0 * q[0].acos();
    Val::Vec3(v / v.norm() * angle)
}

pub const QUAT_METHODS: &[Method<RefCell<[f64; 4]>>] = &[
    Method {
        sig: sig!("toList" []),
        body: |q, _, _| {
            Ok(Val::List(
                q.borrow().iter().map(|&x| Val::Float(x)).collect(),
            ))
        },
    },
    Method {
        sig: sig!("toTuple" []),
        body: |q, _, _| {
            Ok(Val::Tuple(
                q.borrow().iter().map(|&x| Val::Float(x)).collect(),
            ))
        },
    },
    Method {
        sig: sig!("normalise" []),
        body: |q, _, _| normalise(q),
    },
    Method {
        sig: sig!("normalize" []),
        body: |q, _, _| normalise(q),
    },
    Method {
        sig: sig!("asAngleAxis" []),
        body: |q, _, _| Ok(angle_axis(q)),
    },
    Method {
        sig: sig!("asAngleAxisPair" []),
        body: |q, _, _| Ok(angle_axis(q)),
    },
];

/// In place, returning None (measured: (1,2,3,4) becomes (1,2,3,4)/sqrt(30)).
fn normalise(q: &RefCell<[f64; 4]>) -> super::Ret {
    let mut q = q.borrow_mut();
    let n = q.iter().map(|x| x * x).sum::<f64>().sqrt();
    for x in q.iter_mut() {
        *x /= n;
    }
    Ok(Val::None)
}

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
    Method {
        sig: sig!("getCentre" []),
        body: |b, _, _| Ok(Val::Vec3((b.0 + b.1) * 0.5)),
    },
    Method {
        sig: sig!("getCenter" []),
        body: |b, _, _| Ok(Val::Vec3((b.0 + b.1) * 0.5)),
    },
    Method {
        sig: sig!("getSize" []),
        body: |b, _, _| Ok(Val::Vec3(b.1 - b.0)),
    },
    // whether the boxes share a point (closed boxes)
    Method {
        sig: sig!("intersectsWith"[req("bBox", BBox)]),
        body: |b, a, _| {
            let Val::BBox(lo, hi) = a.get("bBox") else {
                unreachable!("bound as a BoundingBox")
            };
            Ok(Val::Bool(
                (0..3).all(|k| b.0[k] <= hi[k] && lo[k] <= b.1[k]),
            ))
        },
    },
];

/// A `BoundingSphere(centrePt, radius)` (the region of a `RandomSpherePacker`).
pub struct BoundingSphere {
    pub centre: Vec3,
    pub radius: f64,
}

const SPHERE_METHODS: &[Method<BoundingSphere>] = &[
    Method {
        sig: sig!("getCentre" []),
        body: |b, _, _| Ok(Val::Vec3(b.centre)),
    },
    Method {
        sig: sig!("getCenter" []),
        body: |b, _, _| Ok(Val::Vec3(b.centre)),
    },
    Method {
        sig: sig!("getRadius" []),
        body: |b, _, _| Ok(Val::Float(b.radius)),
    },
];

native!(BoundingSphere, |s| "BoundingSphere", SPHERE_METHODS);

/// The centre and radius of a `BoundingSphere` value.
pub fn bounding_sphere(v: &Val) -> Option<(Vec3, f64)> {
    super::native::<BoundingSphere>(v).map(|b| (b.centre, b.radius))
}
