//! `esys.lsm.geometry`: spheres and lattice blocks built inside a deck (`SimpleSphere`,
//! `SimpleSphereCollection`, `SimpleBlock`, `CubicBlock`, `HexagBlock`), handed to
//! `sim.createParticles(...)`. Every formula here was measured on the installed ESyS to the last
//! bit (reference_data/esys/findings/packers.md §1-3, lists in reference_data/esys/geometry/):
//! ids 0..N-1 in iteration order, tag 0, and mass `r*r*r` (no 4/3 pi: ESyS's packers give
//! mass r^3, and a `SimpleSphere`'s default mass -1 means r^3 too).

use super::sig::{opt, req, Args, Def, Ty::*};
use super::{Class, Host, LsmError, Method, Obj, Ret, Val};
use crate::math::{v3, Vec3};
use crate::sig;
use std::cell::RefCell;
use std::rc::Rc;

/// One `SimpleSphere`.
#[derive(Debug, Clone, Copy)]
pub struct Sphere {
    pub id: i64,
    pub tag: i64,
    pub pos: Vec3,
    pub radius: f64,
    pub mass: f64,
}

/// A collection of spheres: a `SimpleSphereCollection` or one of the blocks (which are
/// collections in ESyS), with the class it was made as.
#[derive(Debug, Clone)]
pub struct Spheres {
    pub class: &'static str,
    pub items: Vec<Sphere>,
}

/// ESyS's mass of a packed sphere, `r*r*r` left to right (`r.powi(3)` differs in the last bit).
fn cube(r: f64) -> f64 {
    r * r * r
}

fn collection(class: &'static str, items: Vec<Sphere>) -> Val {
    Val::Obj(Obj::Spheres(Rc::new(RefCell::new(Spheres {
        class,
        items,
    }))))
}

/// The three counts of a `dimCount` list.
fn counts(a: &Args) -> Result<[usize; 3], LsmError> {
    let d = a.seq("dimCount").unwrap_or_default();
    let n: Vec<i64> = d.iter().filter_map(|v| v.as_i64()).collect();
    if n.len() != 3 || d.len() != 3 || n.iter().any(|&k| !(1..=MAX_BLOCK_SIDE).contains(&k)) {
        return Err(LsmError::arg(
            0,
            format!(
                "{}(): dimCount must be 3 counts from 1 to {MAX_BLOCK_SIDE}",
                a.name()
            ),
        ));
    }
    let total = (n[0] * n[1] * n[2]) as u64;
    if total > MAX_BLOCK_SPHERES {
        return Err(LsmError::arg(
            0,
            format!("{}(): {total} spheres is more than esys-rs builds in one block (at most {MAX_BLOCK_SPHERES})", a.name()),
        ));
    }
    Ok([n[0] as usize, n[1] as usize, n[2] as usize])
}

/// Spheres along one side of a block, and in one block.
const MAX_BLOCK_SIDE: i64 = 100_000;
const MAX_BLOCK_SPHERES: u64 = 10_000_000;

/// `SimpleBlock(dimCount, radius)`: spacing 2r, first sphere at (r, r, r), x fastest; a block
/// one sphere thick in z is 2D, with z = 0.
fn simple_block(a: &Args, _: &mut dyn Host) -> Ret {
    let [nx, ny, nz] = counts(a)?;
    let r = a.f64("radius");
    let mut items = Vec::with_capacity(nx * ny * nz);
    for k in 0..nz {
        for j in 0..ny {
            for i in 0..nx {
                let at = |n: usize| r + 2.0 * r * n as f64;
                let z = if nz == 1 { 0.0 } else { at(k) };
                items.push(Sphere {
                    id: items.len() as i64,
                    tag: 0,
                    pos: v3(at(i), at(j), z),
                    radius: r,
                    mass: cube(r),
                });
            }
        }
    }
    Ok(collection("SimpleBlock", items))
}

/// ESyS's `Orientation`: which axes a block's (row, across-row, across-layer) directions take.
const ORIENTATIONS: &[(&str, i64, [usize; 3])] = &[
    ("DEFAULT", 0, [0, 2, 1]),
    ("XYZ", 1, [0, 1, 2]),
    ("XZY", 2, [0, 2, 1]),
    ("YXZ", 3, [1, 0, 2]),
    ("YZX", 4, [1, 2, 0]),
    ("ZXY", 5, [2, 0, 1]),
    ("ZYX", 6, [2, 1, 0]),
];

/// The value of `Orientation.NAME`.
pub fn orientation(name: &str) -> Option<i64> {
    ORIENTATIONS.iter().find(|o| o.0 == name).map(|o| o.1)
}

/// Close-packed blocks (`CubicBlock`: FCC, layers ABC; `HexagBlock`: HCP, layers ABAB). In the
/// block's own frame u runs along a row (count 0), v across rows (count 1), w across layers
/// (count 2); i fastest, then the row k, then the layer j. The groupings are ESyS's to the bit:
/// `k*(sqrt(3) r)`, `j*(sqrt(8/3) r)`, `r*(1/sqrt(3))` (`r/sqrt(3)` differs in 12 % of cases).
/// The first sphere is at the origin. DEFAULT orientation is XZY, but XYZ for a 2D block.
fn close_packed(a: &Args, fcc: bool) -> Ret {
    let [n0, n1, n2] = counts(a)?;
    let r = a.f64("radius");
    let o = a.i64("orientation");
    let axes = match ORIENTATIONS.iter().find(|x| x.1 == o) {
        Some(_) if o == 0 && n2 == 1 => [0, 1, 2],
        Some(x) => x.2,
        None => {
            return Err(LsmError::arg(
                2,
                format!(
                    "{}(): orientation must be an Orientation (0 to 6), found {o}",
                    a.name()
                ),
            ))
        }
    };
    let h = 3.0f64.sqrt() * r;
    let wl = (8.0f64 / 3.0).sqrt() * r;
    let c = 1.0 / 3.0f64.sqrt();
    let mut items = Vec::with_capacity(n0 * n1 * n2);
    for j in 0..n2 {
        let (voff, ush) = if fcc {
            ([0.0, 2.0 * r * c, r * c][j % 3], [0, 0, 1][j % 3])
        } else {
            ([0.0, r * c][j % 2], j % 2)
        };
        for k in 0..n1 {
            for i in 0..n0 {
                let sh = (k + ush) % 2;
                let uvw = [
                    2.0 * r * i as f64 + r * sh as f64,
                    voff + k as f64 * h,
                    j as f64 * wl,
                ];
                let mut pos = Vec3::zeros();
                for (d, &axis) in axes.iter().enumerate() {
                    pos[axis] = uvw[d];
                }
                items.push(Sphere {
                    id: items.len() as i64,
                    tag: 0,
                    pos,
                    radius: r,
                    mass: cube(r),
                });
            }
        }
    }
    Ok(collection(
        if fcc { "CubicBlock" } else { "HexagBlock" },
        items,
    ))
}

/// `SimpleSphere(centre, radius, id, tag, mass)`; the positional form is `(id, posn, radius,
/// mass)`. A mass of -1 (the default) means r^3.
fn simple_sphere(a: &Args, _: &mut dyn Host) -> Ret {
    let (pos, radius, id, tag, mass) = if a.has("centre") {
        (
            a.vec3("centre"),
            a.f64("radius"),
            a.i64("id"),
            a.i64("tag"),
            a.f64("mass"),
        )
    } else {
        (
            a.vec3("posn"),
            a.f64("radius"),
            a.i64("id"),
            0,
            a.f64("mass"),
        )
    };
    let mass = if mass == -1.0 { cube(radius) } else { mass };
    Ok(Val::Obj(Obj::Sphere(Rc::new(RefCell::new(Sphere {
        id,
        tag,
        pos,
        radius,
        mass,
    })))))
}

const BLOCK: &[super::P] = &[
    req("dimCount", Seq),
    opt("radius", Float, Def::Float(0.5)),
    opt("orientation", Int, Def::Int(0)),
];

pub const CLASSES: &[Class] = &[
    Class {
        module: "esys.lsm.geometry",
        sig: sig!("SimpleSphere" [opt("centre", Vec3, Def::Absent), opt("radius", Float, Def::Float(1.0)), opt("id", Int, Def::Int(0)), opt("tag", Int, Def::Int(0)), opt("mass", Float, Def::Float(-1.0))] | [req("id", Int), req("posn", Vec3), req("radius", Float), req("mass", Float)]),
        new: simple_sphere,
    },
    Class {
        module: "esys.lsm.geometry",
        sig: sig!("SimpleSphereCollection" []),
        new: |_, _| Ok(collection("SimpleSphereCollection", Vec::new())),
    },
    Class {
        module: "esys.lsm.geometry",
        sig: sig!("SimpleBlock" [req("dimCount", Seq), opt("radius", Float, Def::Float(0.5))]),
        new: simple_block,
    },
    Class {
        module: "esys.lsm.geometry",
        sig: super::Sig {
            name: "CubicBlock",
            overloads: &[BLOCK],
        },
        new: |a, _| close_packed(a, true),
    },
    Class {
        module: "esys.lsm.geometry",
        sig: super::Sig {
            name: "HexagBlock",
            overloads: &[BLOCK],
        },
        new: |a, _| close_packed(a, false),
    },
];

/// A `SimpleSphere` value's data, or a particle object's (both can go to `createParticles`).
pub fn sphere_of(v: &Val) -> Option<Sphere> {
    match v {
        Val::Obj(Obj::Sphere(s)) => Some(*s.borrow()),
        Val::Obj(Obj::Particle(p, _)) => {
            let p = p.borrow();
            Some(Sphere {
                id: p.id,
                tag: p.tag,
                pos: p.pos,
                radius: p.radius,
                mass: p.mass,
            })
        }
        _ => None,
    }
}

/// The items of a collection as `SimpleSphere` copies (iteration in the deck).
pub fn items(c: &RefCell<Spheres>) -> Vec<Val> {
    c.borrow()
        .items
        .iter()
        .map(|s| Val::Obj(Obj::Sphere(Rc::new(RefCell::new(*s)))))
        .collect()
}

/// `getBBox()`: per component the min of p - r and the max of p + r (measured).
fn bbox(items: &[Sphere]) -> Val {
    let inf = Vec3::repeat(f64::INFINITY);
    let (lo, hi) = items.iter().fold((inf, -inf), |(lo, hi), s| {
        let r = Vec3::repeat(s.radius);
        (lo.inf(&(s.pos - r)), hi.sup(&(s.pos + r)))
    });
    Val::BBox(lo, hi)
}

pub const COLLECTION_METHODS: &[Method<RefCell<Spheres>>] = &[
    Method {
        sig: sig!("getNumSpheres" []),
        body: |c, _, _| Ok(Val::Int(c.borrow().items.len() as i64)),
    },
    Method {
        sig: sig!("getBBox" []),
        body: |c, _, _| Ok(bbox(&c.borrow().items)),
    },
    Method {
        sig: sig!("translate"[req("translation", Vec3)]),
        body: |c, a, _| {
            let t = a.vec3("translation");
            for s in c.borrow_mut().items.iter_mut() {
                s.pos += t;
            }
            Ok(Val::None)
        },
    },
    // by |axis| radians about the axis through axisPt, ESyS's (clockwise) sense; the keyword is
    // `axisPt` for collections and blocks, `pt` for a SimpleSphere (measured)
    Method {
        sig: sig!("rotate" [req("axis", Vec3), req("axisPt", Vec3)]),
        body: |c, a, _| {
            let (axis, pt) = (a.vec3("axis"), a.vec3("axisPt"));
            for s in c.borrow_mut().items.iter_mut() {
                s.pos = super::collections::rotate(s.pos, axis, pt);
            }
            Ok(Val::None)
        },
    },
    // stores a copy, id and tag as given (measured)
    Method {
        sig: sig!("create"[req("sphere", Any)]),
        body: |c, a, _| {
            let s = sphere_of(a.get("sphere")).ok_or_else(|| {
                LsmError::arg(
                    0,
                    format!(
                        "create() needs a SimpleSphere, found {}",
                        a.get("sphere").type_name()
                    ),
                )
            })?;
            c.borrow_mut().items.push(s);
            Ok(Val::Obj(Obj::Sphere(Rc::new(RefCell::new(s)))))
        },
    },
];

type S = RefCell<Sphere>;

fn set_pos(s: &mut Sphere, a: &Args) {
    s.pos = a.vec3("position");
}

fn set_radius(s: &mut Sphere, a: &Args) {
    s.radius = a.f64("radius");
}

pub const SPHERE_METHODS: &[Method<S>] = &[
    get!(Sphere, "getId", |s: &Sphere| Val::Int(s.id)),
    get!(Sphere, "getTag", |s: &Sphere| Val::Int(s.tag)),
    get!(Sphere, "getPosn", |s: &Sphere| Val::Vec3(s.pos)),
    get!(Sphere, "getPos", |s: &Sphere| Val::Vec3(s.pos)),
    get!(Sphere, "getCentre", |s: &Sphere| Val::Vec3(s.pos)),
    get!(Sphere, "getCenter", |s: &Sphere| Val::Vec3(s.pos)),
    get!(Sphere, "getRadius", |s: &Sphere| Val::Float(s.radius)),
    get!(Sphere, "getRad", |s: &Sphere| Val::Float(s.radius)),
    get!(Sphere, "getMass", |s: &Sphere| Val::Float(s.mass)),
    set!(Sphere, "setId", "id", Int, |s: &mut Sphere, a: &Args| s
        .id =
        a.i64("id")),
    set!(Sphere, "setTag", "tag", Int, |s: &mut Sphere, a: &Args| s
        .tag =
        a.i64("tag")),
    set!(
        Sphere,
        "setMass",
        "mass",
        Float,
        |s: &mut Sphere, a: &Args| s.mass = a.f64("mass")
    ),
    set!(Sphere, "setPosn", "position", Vec3, set_pos),
    set!(Sphere, "setPos", "position", Vec3, set_pos),
    set!(Sphere, "setCentre", "position", Vec3, set_pos),
    set!(Sphere, "setCenter", "position", Vec3, set_pos),
    set!(Sphere, "setRadius", "radius", Float, set_radius),
    set!(Sphere, "setRad", "radius", Float, set_radius),
    Method {
        sig: sig!("rotate" [req("axis", Vec3), req("pt", Vec3)]),
        body: |x: &S, a, _| {
            let mut s = x.borrow_mut();
            s.pos = super::collections::rotate(s.pos, a.vec3("axis"), a.vec3("pt"));
            Ok(Val::None)
        },
    },
    set!(
        Sphere,
        "translate",
        "translation",
        Vec3,
        |s: &mut Sphere, a: &Args| { s.pos += a.vec3("translation") }
    ),
];
